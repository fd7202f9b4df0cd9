solve inputs/commented_problem.hpn simple.hpn
# covers E0205
