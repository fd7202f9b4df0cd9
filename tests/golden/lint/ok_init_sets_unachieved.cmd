lint inputs/init_sets_problem.hpn
