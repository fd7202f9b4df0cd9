lint warn_level_gap.hpn --werror
