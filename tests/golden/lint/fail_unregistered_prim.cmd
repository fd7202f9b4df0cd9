lint inputs/prim_domain.hpn inputs/prim_problem.hpn
