ir inputs/rooms-domain.pddl inputs/rooms-p1.pddl
