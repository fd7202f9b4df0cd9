solve inputs/pddl_roads_domain.pddl inputs/pddl_huge_cost.pddl
