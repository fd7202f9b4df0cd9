lint ../../pddl/deliver-domain.pddl inputs/pddl_mismatch.pddl
