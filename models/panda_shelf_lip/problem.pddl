; The Panda puts the box b1 from the table onto the shelf, over its lip.
(define (problem panda-shelf-lip)
  (:domain blocks)
  (:objects panda - robot b1 - movable table shelf - surface)
  (:init (handempty panda) (on b1 table) (clear b1))
  (:goal (on b1 shelf)))
