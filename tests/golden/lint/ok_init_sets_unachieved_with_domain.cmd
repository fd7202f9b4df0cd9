lint inputs/rooms.hpn inputs/init_sets_problem.hpn
