; The Sussman anomaly with a fourth, spare block d on the table.
(define (problem sussman4)
  (:domain blocks)
  (:objects a b c d - block)
  (:init
    (on c a)
    (ontable a)
    (ontable b)
    (ontable d)
    (clear c)
    (clear b)
    (clear d))
  (:goal (and (on a b) (on b c))))
