(define (problem x) (:domain elsewhere) (:objects a - place) (:init) (:goal (and (at depot a))))
