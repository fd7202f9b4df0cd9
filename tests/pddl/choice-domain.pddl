; One action, two ways to apply it: (or (p) (q)), where p needs (never),
; which needs r deleted, which nothing does, and q can be made. The two
; conjuncts share the primitive finish(): a forward search that took them
; for one action (the first) would answer "no plan".
(define (domain choice)
  (:requirements :adl)
  (:predicates (p) (q) (r) (never) (done))
  (:action make-never :parameters () :precondition (not (r)) :effect (never))
  (:action make-p :parameters () :precondition (never) :effect (p))
  (:action make-q :parameters () :precondition (r) :effect (q))
  (:action finish :parameters () :precondition (or (p) (q)) :effect (done)))
