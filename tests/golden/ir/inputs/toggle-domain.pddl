; Conditional effects in the IR: a switch that toggles its lamp, and a
; sweep that clears every marked cell but the one it stands on.
(define (domain toggle)
  (:requirements :typing :adl)
  (:types lamp cell)
  (:predicates (on ?l - lamp) (marked ?c - cell) (here ?c - cell))
  (:action flip
    :parameters (?l - lamp)
    :effect (and (when (on ?l) (not (on ?l))) (when (not (on ?l)) (on ?l))))
  (:action sweep
    :parameters (?c - cell)
    :precondition (here ?c)
    :effect (forall (?d - cell) (when (and (marked ?d) (not (= ?d ?c))) (not (marked ?d))))))
