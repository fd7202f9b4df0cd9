; Derived predicates: a room is reachable from the start through open
; doors (a recursive rule), and cut off when it is not (negation, one
; stratum up). The goal needs the key from a far room and then a room cut off.
(define (domain rooms)
  (:requirements :typing :adl :derived-predicates)
  (:types room key)
  (:predicates (start ?r - room) (door ?a ?b - room) (open ?a ?b - room)
               (reach ?r - room) (cut-off ?r - room)
               (at ?k - key ?r - room) (have ?k - key))
  (:derived (reach ?r - room)
    (or (start ?r) (exists (?s - room) (and (reach ?s) (open ?s ?r)))))
  (:derived (cut-off ?r - room) (not (reach ?r)))
  (:action open-door
    :parameters (?a ?b - room)
    :precondition (and (reach ?a) (door ?a ?b) (not (open ?a ?b)))
    :effect (open ?a ?b))
  (:action close-door
    :parameters (?a ?b - room)
    :precondition (open ?a ?b)
    :effect (not (open ?a ?b)))
  (:action take
    :parameters (?k - key ?r - room)
    :precondition (and (reach ?r) (at ?k ?r))
    :effect (and (have ?k) (not (at ?k ?r)))))
