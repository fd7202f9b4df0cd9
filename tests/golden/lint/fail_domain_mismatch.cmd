lint simple.hpn inputs/mismatch.hpn
