validate ../../../examples/blocks/domain.hpn ../../../examples/blocks/problem.hpn inputs/plan_syntax.txt
# covers E0804
