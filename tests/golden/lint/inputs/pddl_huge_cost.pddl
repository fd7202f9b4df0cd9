; Costs are summed in floating point: 1e308 twice is infinite.
(define (problem huge-cost) (:domain roads)
  (:objects a b c)
  (:init (at a) (road a b) (road b c) (= (dist a b) 1e308) (= (dist b c) 1e308))
  (:goal (at c)))
