lint inputs/unknown_names_problem.hpn
