; The opposite start: the token on pad_c (left), on the side away from the folded arm; goal pad_a.
(define (problem planar2r-relay-flip)
  (:domain pads)
  (:objects arm - robot token - token pad_a pad_b pad_c - pad)
  (:init (handempty arm) (on token pad_c))
  (:goal (on token pad_a)))
