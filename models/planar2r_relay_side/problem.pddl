; As planar2r_relay, the token gripped from the side by a parallel gripper: it goes from pad_a
; (right of the arm) to pad_c (left of it); pad_b in front may relay it.
(define (problem planar2r-relay-side)
  (:domain pads)
  (:objects arm - robot token - token pad_a pad_b pad_c - pad)
  (:init (handempty arm) (on token pad_a))
  (:goal (on token pad_c)))
