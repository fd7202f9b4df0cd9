lint inputs/unknown_type_problem.hpn
