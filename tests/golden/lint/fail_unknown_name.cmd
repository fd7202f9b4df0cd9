lint inputs/names_domain.hpn inputs/names_problem.hpn
