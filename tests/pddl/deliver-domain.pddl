; A typed domain with constants, equality, negative preconditions and costs.
(define (domain deliver)
  (:requirements :strips :typing :negative-preconditions :equality :action-costs)
  (:types place thing - object truck parcel - thing)
  (:constants depot - place)
  (:predicates (at ?t - thing ?p - place) (in ?x - parcel ?t - truck) (road ?a ?b - place) (busy ?t - truck))
  (:functions (total-cost) - number)
  (:action drive
    :parameters (?t - truck ?from ?to - place)
    :precondition (and (at ?t ?from) (road ?from ?to) (not (= ?from ?to)) (not (busy ?t)))
    :effect (and (not (at ?t ?from)) (at ?t ?to) (increase (total-cost) 3)))
  (:action load
    :parameters (?x - parcel ?t - truck ?p - place)
    :precondition (and (at ?x ?p) (at ?t ?p))
    :effect (and (not (at ?x ?p)) (in ?x ?t) (increase (total-cost) 1)))
  (:action unload
    :parameters (?x - parcel ?t - truck ?p - place)
    :precondition (and (in ?x ?t) (at ?t ?p))
    :effect (and (not (in ?x ?t)) (at ?x ?p) (increase (total-cost) 1))))
