solve ../../../examples/wash/domain.hpn inputs/belief/in_obstacle.hpn
