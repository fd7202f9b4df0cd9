; 90 cells and one action, `toggle`, of 270 conditional effects: more than
; hpn writes as one operator per effect, so it is one wide operator
; (docs/pddl.md). A marked cell loses its mark and is done; a done cell is
; marked. A cell both marked and done loses its mark and gets it back: the
; add wins, as PDDL says.
(define (domain toggles)
  (:requirements :adl :conditional-effects)
  (:types cell)
  (:predicates (mark ?c - cell) (done ?c - cell) (stamped ?c - cell))
  (:action toggle
    :parameters ()
    :precondition (and)
    :effect (forall (?c - cell)
              (and (when (mark ?c) (and (not (mark ?c)) (done ?c)))
                   (when (done ?c) (mark ?c)))))
  (:action stamp
    :parameters (?c - cell)
    :precondition (and (mark ?c) (done ?c))
    :effect (stamped ?c)))
