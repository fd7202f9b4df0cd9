validate ../../../examples/blocks/domain.hpn ../../../examples/blocks/problem.hpn inputs/plan_illegal.txt
# covers E0805
