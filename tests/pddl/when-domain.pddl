; Conditional effects: what the robot holds goes with it (forall and when),
; the lights go out behind it but where it goes (an equality in a
; condition), and a place it enters is lit if it was dark (a disjunctive
; condition).
(define (domain carry)
  (:requirements :typing :adl)
  (:types item place)
  (:predicates (robot-at ?p - place) (at ?i - item ?p - place) (held ?i - item)
               (lit ?p - place) (dark ?p - place))
  (:action go
    :parameters (?from ?to - place)
    :precondition (and (robot-at ?from) (not (= ?from ?to)))
    :effect (and (robot-at ?to) (not (robot-at ?from))
                 (forall (?i - item) (when (held ?i) (and (at ?i ?to) (not (at ?i ?from)))))
                 (forall (?p - place) (when (and (lit ?p) (not (= ?p ?to))) (not (lit ?p))))
                 (when (or (dark ?to) (not (lit ?to))) (and (lit ?to) (not (dark ?to))))))
  (:action grab
    :parameters (?i - item ?p - place)
    :precondition (and (robot-at ?p) (at ?i ?p) (lit ?p) (not (held ?i)))
    :effect (held ?i))
  (:action drop
    :parameters (?i - item)
    :precondition (held ?i)
    :effect (not (held ?i))))
