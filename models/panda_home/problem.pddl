; The 5 cm box moves 40 cm into the goal region, and the arm returns home (where it starts).
(define (problem panda-home)
  (:domain blocks_home)
  (:objects panda - robot b1 - movable table goal - surface)
  (:init (handempty panda) (on b1 table) (clear b1) (at panda home))
  (:goal (and (on b1 goal) (at panda home))))
