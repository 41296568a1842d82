; A four-box tower bottom-up on the spot, which a fifth box b5 occupies at the start: b5 must be
; moved away first. place has no clear precondition on a surface, so the 8-action plan that
; leaves b5 where it is is symbolically valid but geometrically infeasible.
(define (problem panda-tower4-blocked)
  (:domain blocks)
  (:objects panda - robot b1 b2 b3 b4 b5 - movable table spot - surface)
  (:init (handempty panda)
         (on b1 table) (on b2 table) (on b3 table) (on b4 table) (on b5 spot)
         (clear b1) (clear b2) (clear b3) (clear b4) (clear b5))
  (:goal (and (on b1 spot) (on b2 b1) (on b3 b2) (on b4 b3))))
