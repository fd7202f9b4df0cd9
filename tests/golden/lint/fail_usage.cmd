solve --fail-rate 2 domain.hpn problem.hpn
# covers E0808
