lint simple.hpn inputs/no_for.hpn
