; Forty layers, each of two facts that both need both facts of the layer
; below: h_add's price doubles with every layer (2^40 at the top), which
; the relaxed exploration once queued by bucket and never finished.
(define (domain doubling) (:requirements :strips)
 (:predicates (left ?l) (right ?l) (above ?low ?high))
 (:action raise-left :parameters (?low ?high)
   :precondition (and (above ?low ?high) (left ?low) (right ?low)) :effect (left ?high))
 (:action raise-right :parameters (?low ?high)
   :precondition (and (above ?low ?high) (left ?low) (right ?low)) :effect (right ?high)))
