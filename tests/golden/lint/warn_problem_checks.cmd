lint inputs/warn_domain.hpn inputs/warn_problem.hpn
