; Roads: home <-> kitchen -> lab (closed), plus a useless loop road home -> home.
(define (problem fetch)
  (:domain reach)
  (:objects r - robot kitchen lab - location)
  (:init
    (at r home)
    (road home home)
    (road home kitchen)
    (road kitchen home)
    (road kitchen lab)
    (road lab kitchen)
    (closed lab))
  (:goal (and (visited kitchen) (at r home))))
