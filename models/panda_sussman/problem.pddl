; The Sussman anomaly: c sits on a, b on the table; build a on b on c.
(define (problem panda-sussman)
  (:domain blocks)
  (:objects panda - robot a b c - movable table - surface)
  (:init (handempty panda) (on c a) (on a table) (on b table) (clear c) (clear b))
  (:goal (and (on a b) (on b c))))
