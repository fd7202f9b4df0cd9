; Lint warnings of a PDDL domain name its actions and predicates as written,
; not the operators hpn translates each action into (one per effect).
(define (domain move-world)
  (:requirements :strips :typing :negative-preconditions)
  (:types room ball)
  (:predicates (at-robby ?r - room) (at ?b - ball ?r - room) (free) (carry ?b - ball)
               (visited ?r - room) (lit ?r - room) (painted ?r - room) (door ?a ?b - room))
  (:action move
    :parameters (?from ?to - room)
    :precondition (and (at-robby ?from) (door ?from ?to) (lit ?to))
    :effect (and (not (at-robby ?from)) (at-robby ?to) (visited ?to)))
  (:action pick
    :parameters (?b - ball ?r - room)
    :precondition (and (at ?b ?r) (at-robby ?r) (free) (free))
    :effect (and (carry ?b) (not (at ?b ?r)) (not (free))))
  (:action drop
    :parameters (?b - ball ?r - room)
    :precondition (and (carry ?b) (at-robby ?r))
    :effect (and (at ?b ?r) (free) (not (carry ?b))))
  (:action paint
    :parameters (?r - room)
    :precondition (and (at-robby ?r) (lit ?r) (not (lit ?r)))
    :effect (and (painted ?r) (visited ?r))))
