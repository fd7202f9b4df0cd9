; Types as IPC domains write them: `shelf` declared under `object` and again
; under `surface` (storage), a parameter of an `either` type, and a problem
; whose object `cart` has the name of its type (tidybot).
(define (domain kinds)
  (:requirements :strips :typing)
  (:types shelf room - object
          surface cart - object
          box shelf - surface)
  (:predicates (on ?x - box ?s - surface) (clear ?s - (either shelf box)) (holding ?b - box) (free ?c - cart)
               (near ?c - cart ?s - surface))
  (:action lift
    :parameters (?c - cart ?b - box ?s - (either shelf box))
    :precondition (and (free ?c) (on ?b ?s) (clear ?b) (near ?c ?s))
    :effect (and (not (free ?c)) (holding ?b) (not (on ?b ?s)) (clear ?s)))
  (:action drop
    :parameters (?c - cart ?b - box ?s - (either shelf box))
    ; (near?c ...) as IPC's zenotravel writes (aircraft?a): a ? starts a word
    :precondition (and (holding ?b) (clear ?s) (near?c ?s))
    :effect (and (free ?c) (not (holding ?b)) (on ?b ?s) (not (clear ?s)))))
