; Block B must end in the red region or in the green one (PDDLStream's `dual` goal), stated as
; the disjunction it is: lgp compiles it to a goal with two alternatives, and the result says
; which one the solution met. Red is near but block C fills it; green is free but farther.
(define (problem gantry-dual)
  (:domain gantry)
  (:objects g - robot b c - block left red green - region)
  (:init (handempty g) (on b left) (on c red))
  (:goal (or (on b red) (on b green))))
