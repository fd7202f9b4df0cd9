solve ../ir/inputs/toggle-domain.pddl ../ir/inputs/toggle-p1.pddl --timeout 0
# covers E0811
