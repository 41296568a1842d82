; models/gantry_dual over the gantry domain with unit action costs.
(define (problem gantry-dual-costs)
  (:domain gantry)
  (:objects g - robot b c - block left red green - region)
  (:init (handempty g) (on b left) (on c red) (= (total-cost) 0))
  (:goal (or (on b red) (on b green)))
  (:metric minimize (total-cost)))
