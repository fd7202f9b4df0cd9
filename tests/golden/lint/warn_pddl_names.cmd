lint inputs/names_domain.pddl inputs/names_problem.pddl
