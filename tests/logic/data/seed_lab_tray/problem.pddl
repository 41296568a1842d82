; The seed lab with a third surface, the tray: the box must end on any surface but the table,
; with every robot's hand empty. The problem declares the requirements its goal needs (the
; seed-lab domain does not); lgp compiles the goal to handempty(r) & (on(box,shelf) | on(box,tray)).
(define (problem box-off-the-table)
  (:domain seed-lab)
  (:requirements :existential-preconditions :universal-preconditions :equality)
  (:objects r - robot box - movable table shelf tray - surface)
  (:init (handempty r) (on box table))
  (:goal (and (exists (?s - surface) (and (on box ?s) (not (= ?s table))))
              (forall (?x - robot) (handempty ?x)))))
