lint inputs/nodomain/problem.hpn
