ir wash.hpn inputs/wash_one.hpn
