lint plugin/undeclared.hpn
