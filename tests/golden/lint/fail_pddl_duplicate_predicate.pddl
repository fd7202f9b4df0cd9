; A predicate declared twice, with two arities: reported once, where it is
; declared again (it was an "out of memory" before).
(define (domain twice) (:requirements :strips)
  (:predicates (p ?x) (p ?x ?y))
  (:action a :parameters (?y) :precondition (p ?y) :effect (not (p ?y))))
