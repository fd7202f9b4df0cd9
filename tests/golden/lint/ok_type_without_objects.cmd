lint inputs/no_rooms_problem.hpn
