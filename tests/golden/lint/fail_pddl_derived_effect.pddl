; A derived predicate holds by its rules alone: an action cannot set it.
(define (domain derived-effect) (:requirements :strips :derived-predicates)
  (:predicates (p ?x) (d ?x) (q ?x))
  (:derived (d ?x) (p ?x))
  (:action a :parameters (?y) :precondition (q ?y) :effect (d ?y)))
