(define (problem names-1) (:domain move-world)
  (:objects a b - room b1 - ball)
  (:init (at-robby a) (at b1 a) (free) (door a b) (door b a) (lit a) (lit b))
  (:goal (and (at b1 b))))
