lint --plugin roads.so plugin/undeclared.hpn
