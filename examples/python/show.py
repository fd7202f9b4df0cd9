"""Prints an hpn.solve document the way `hpn solve` prints a run (the plan's
steps, then the outcome line without its timing), for the examples' golden
outputs."""


def show(doc):
    lines = []
    for s in doc["plan"]:
        lines.append(f"{s['step']}. {s['prim']}({', '.join(s['args'])})" + ("" if s["ok"] else " [failed]"))
    st = doc["stats"]
    lines.append(f"{doc['status']}: problems={st['problems']} longest={st['longest']} steps={st['steps']} "
                 f"replans={st['replans']} expansions={st['expansions']}")
    if "explanation" in doc:
        lines.append(doc["explanation"])
    return "\n".join(lines) + "\n"
