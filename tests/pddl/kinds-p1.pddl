; Move box a from shelf s1 onto box b; the cart is near every surface.
(define (problem kinds-p1)
  (:domain kinds)
  (:objects s1 s2 - shelf a b - box cart - cart)
  (:init (on a s1) (on b s2) (clear a) (clear b) (free cart)
         (near cart s1) (near cart s2) (near cart a) (near cart b))
  (:goal (and (on a b) (clear s1))))
