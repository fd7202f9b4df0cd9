solve ../../../examples/blocks/domain.hpn ../../../examples/blocks/problem.hpn --memory-limit 1
# covers E0812
