; The Sussman anomaly: c sits on a; build the tower a on b on c.
(define (problem sussman)
  (:domain blocks)
  (:objects a b c - block)
  (:init
    (on c a)
    (ontable a)
    (ontable b)
    (clear c)
    (clear b))
  (:goal (and (on a b) (on b c))))
