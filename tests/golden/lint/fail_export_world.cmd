export-pddl ../../../examples/wash/domain.hpn ../../../examples/wash/problem.hpn -o /tmp/hpn_golden_export
# covers E0803
