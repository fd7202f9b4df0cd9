export-pddl inputs/unexportable.hpn inputs/unexportable_problem.hpn -o /tmp/hpn_golden_export
# covers E0807
