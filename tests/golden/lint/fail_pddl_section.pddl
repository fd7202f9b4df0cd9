(define (domain d)
  (:predicates (p ?x))
  (:actoin a :parameters (?x) :precondition (p ?x) :effect (not (p ?x))))
