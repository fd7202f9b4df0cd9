; A problem without a goal is an error, not an empty goal.
(define (problem no-goal) (:domain deliver) (:objects a) (:init))
