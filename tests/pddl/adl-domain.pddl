; ADL conditions (no conditional effects): disjunction, imply, exists, forall,
; negation of any formula, equality. A room's door opens when every switch
; wired to it is on (a guarded forall over a static predicate) and nobody
; is inside it (the negation of an exists); a switch is flipped by someone
; standing in its room or holding a remote (or).
(define (domain lights)
  (:requirements :adl :typing)
  (:types room agent switch - object remote - object)
  (:predicates (in ?a - agent ?r - room) (wired ?s - switch ?r - room) (on ?s - switch)
               (located ?s - switch ?r - room) (holds ?a - agent ?x - remote) (open ?r - room)
               (adjacent ?r1 ?r2 - room))
  (:action flip
    :parameters (?a - agent ?s - switch)
    :precondition (and (not (on ?s))
                       (or (exists (?x - remote) (holds ?a ?x))
                           (exists (?r - room) (and (in ?a ?r) (located ?s ?r)))))
    :effect (on ?s))
  (:action open-door
    :parameters (?a - agent ?r - room)
    :precondition (and (forall (?s - switch) (imply (wired ?s ?r) (on ?s)))
                       (not (exists (?b - agent) (in ?b ?r)))
                       (not (open ?r)))
    :effect (open ?r))
  (:action walk
    :parameters (?a - agent ?from ?to - room)
    :precondition (and (in ?a ?from) (or (adjacent ?from ?to) (adjacent ?to ?from)) (not (= ?from ?to)))
    :effect (and (not (in ?a ?from)) (in ?a ?to))))
