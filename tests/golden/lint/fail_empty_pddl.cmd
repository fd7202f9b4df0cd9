lint ../ir/inputs/comments-only.pddl
# an empty PDDL file is read as PDDL (E0009), not as .hpn
