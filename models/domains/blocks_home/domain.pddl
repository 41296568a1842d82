; The blocks domain (models/domains/blocks) with one named configuration, home (a constant: the
; scene names its joint values), and an action that moves a robot there. (at ?r ?c): robot ?r's
; joints are at configuration ?c. pick, place and stack delete (at ?r home): their keyframes put
; the hand at a box, not at home, so a state keeps saying only what holds. move takes the robot
; to a configuration it is not at, through free space; nothing changes hands.
(define (domain blocks_home)
  (:requirements :strips :typing :negative-preconditions :equality)
  (:types robot target conf - object
          movable surface - target)
  (:constants home - conf)
  (:predicates
    (handempty ?r - robot)
    (holding ?r - robot ?b - movable)
    (on ?b - movable ?s - target)
    (clear ?t - target)
    (at ?r - robot ?c - conf))
  (:action pick
    :parameters (?r - robot ?b - movable ?s - target)
    :precondition (and (handempty ?r) (on ?b ?s) (clear ?b))
    :effect (and (holding ?r ?b) (clear ?s) (not (handempty ?r)) (not (on ?b ?s)) (not (at ?r home))))
  (:action place
    :parameters (?r - robot ?b - movable ?s - surface)
    :precondition (and (holding ?r ?b))
    :effect (and (on ?b ?s) (handempty ?r) (not (holding ?r ?b)) (not (at ?r home))))
  (:action stack
    :parameters (?r - robot ?b - movable ?c - movable)
    :precondition (and (holding ?r ?b) (clear ?c) (not (= ?b ?c)))
    :effect (and (on ?b ?c) (handempty ?r) (not (holding ?r ?b)) (not (clear ?c)) (not (at ?r home))))
  (:action move
    :parameters (?r - robot ?c - conf)
    :precondition (and (not (at ?r ?c)))
    :effect (and (at ?r ?c))))
