;; An object of a type the domain does not declare: the caret is at the type.
(define (problem x) (:domain deliver)
  (:objects a - plaice)
  (:init) (:goal (and)))
