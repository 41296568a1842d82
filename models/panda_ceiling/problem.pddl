; After Lagriffoul et al. 2018, problem 2: b1 rests on the table under a low ceiling where single
; boxes can be picked and placed but no tower of three fits. The shortest plan (stack b2, b3 on b1
; where it stands) is symbolically valid but geometrically infeasible; b1 must move out first.
(define (problem panda-ceiling)
  (:domain blocks)
  (:objects panda - robot b1 b2 b3 - movable table open - surface)
  (:init (handempty panda) (on b1 table) (on b2 table) (on b3 table) (clear b1) (clear b2) (clear b3))
  (:goal (and (on b2 b1) (on b3 b2))))
