validate ../../../examples/blocks/domain.hpn ../../../examples/blocks/problem.hpn inputs/plan_short.txt
# covers E0805
