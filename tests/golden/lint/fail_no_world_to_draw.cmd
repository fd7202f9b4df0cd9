render ../../../examples/blocks/domain.hpn ../../../examples/blocks/problem.hpn -o /tmp/hpn_golden.svg
# covers E0802
