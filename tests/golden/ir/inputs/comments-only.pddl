; a PDDL file with nothing but a comment
