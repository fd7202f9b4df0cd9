(define (domain d)
  (:requirements :strips :typing)
  (:types tool toy - object
          hammer - tool
          hammer - toy)
  (:predicates (held ?h - hammer)))
