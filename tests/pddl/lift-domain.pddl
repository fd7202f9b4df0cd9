; A precondition whose disjunctive normal form is too large (2^10
; conjuncts): hpn lifts it into derived predicates, as Fast Downward does.
(define (domain lift)
  (:requirements :typing :adl)
  (:types t)
  (:predicates (p ?x - t) (q ?x - t) (blocked ?x - t) (done))
  (:action make-p :parameters (?x - t) :precondition (not (blocked ?x)) :effect (p ?x))
  (:action make-q :parameters (?x - t) :effect (and (q ?x) (not (blocked ?x))))
  (:action finish
    :parameters ()
    :precondition (forall (?x - t) (or (p ?x) (and (q ?x) (exists (?y - t) (p ?y)))))
    :effect (done)))
