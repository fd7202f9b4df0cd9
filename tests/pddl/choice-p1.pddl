(define (problem choice-p1) (:domain choice) (:init (r)) (:goal (done)))
