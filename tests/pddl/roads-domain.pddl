; Action costs that are functions of the objects: a drive costs the length
; of its road, given per pair of places in the problem's :init.
(define (domain roads)
  (:requirements :strips :typing :action-costs)
  (:types place vehicle)
  (:predicates (at ?v - vehicle ?p - place) (road ?a ?b - place) (visited ?p - place))
  (:functions (total-cost) - number (road-length ?a ?b - place) - number (toll) - number)
  (:action drive
    :parameters (?v - vehicle ?from ?to - place)
    :precondition (and (at ?v ?from) (road ?from ?to))
    :effect (and (not (at ?v ?from)) (at ?v ?to) (visited ?to) (increase (total-cost) (road-length ?from ?to))))
  (:action ferry
    :parameters (?v - vehicle ?from ?to - place)
    :precondition (and (at ?v ?from))
    :effect (and (not (at ?v ?from)) (at ?v ?to) (increase (total-cost) (toll)))))
