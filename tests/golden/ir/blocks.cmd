ir ../../../examples/blocks/domain.hpn ../../../examples/blocks/problem.hpn
