lint inputs/mismatch.hpn simple.hpn --werror
