lint simple.hpn inputs/rooms_problem.hpn
