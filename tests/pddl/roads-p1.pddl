; The short way round (a-b-d, 2 + 3) is cheaper than the direct road (a-d,
; 20) and the ferry (toll 9); c-d has no length, so no drive uses it.
(define (problem roads-p1)
  (:domain roads)
  (:objects a b c d - place car - vehicle)
  (:init (at car a) (road a b) (road b d) (road a d) (road a c) (road c d)
         (= (road-length a b) 2) (= (road-length b d) 3) (= (road-length a d) 20) (= (road-length a c) 1)
         (= (toll) 9) (= (total-cost) 0))
  (:goal (and (at car d) (visited d)))
  (:metric minimize (total-cost)))
