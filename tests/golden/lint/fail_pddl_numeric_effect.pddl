(define (domain d)
  (:requirements :strips :action-costs)
  (:predicates (p))
  (:functions (fuel) - number)
  (:action a
    :effect (and (p) (increase (fuel) 1))))
