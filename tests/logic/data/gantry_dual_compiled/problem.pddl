; Block B must end in the red region or in the green one ((done) compiles the disjunction).
; Red is near but block C fills it; green is free but farther.
(define (problem gantry-dual)
  (:domain gantry-dual)
  (:objects g - robot b c - block left - region)
  (:init (handempty g) (wanted b) (on b left) (on c red))
  (:goal (done)))
