; The seed lesson's Problem 1 (a): I = {At(q_start)}; the plan the lesson names,
; MoveTo(q1), MoveTo(q2), MoveTo(q3), is the goal: each of its moves made, ending At(q3).
(define (problem seed-problem1)
  (:domain moves)
  (:objects arm - robot q_start q1 q2 q3 - conf)
  (:init (at arm q_start))
  (:goal (and (at arm q3) (went arm q_start q1) (went arm q1 q2) (went arm q2 q3))))
