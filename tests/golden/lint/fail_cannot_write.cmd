render ../../../examples/wash/domain.hpn ../../../examples/wash/problem.hpn -o /nonexistent-dir/world.svg
# covers E0801
