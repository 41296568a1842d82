; After Lagriffoul et al. 2018, "non-monotonic": the goal spot is taken by b2, which must be moved
; away first. place has no clear precondition on a surface, so pick(b1) ; place(b1 spot) is
; symbolically valid but geometrically infeasible (b1 would overlap b2).
(define (problem panda-nonmonotonic)
  (:domain blocks)
  (:objects panda - robot b1 b2 - movable table spot - surface)
  (:init (handempty panda) (on b1 table) (on b2 spot) (clear b1) (clear b2))
  (:goal (on b1 spot)))
