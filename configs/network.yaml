# How `fictel master` and `fictel replica` reach each other and when they stop (docs/network.md).
# Layered under every scenario for the two node commands only; `--set dds.peers=[10.0.0.2]`.
dds:
  domain_id: 0
  interface: ""             # a name (lo, eth0) or an address (10.0.0.2); "": Cyclone's choice
  peers: []                 # the other host's addresses: unicast discovery (multicast off)
  topic_prefix: fictel      # topics rt/fictel/command and rt/fictel/feedback
  liveliness_lease_s: 0.2   # [s] a writer silent this long is reported lost (a stall of the
                            # other process shorter than this is not a loss)
  secure: false             # DDS Security (--secure): authenticated, access-controlled, encrypted
  security:
    dir: ""                 # what scripts/make_test_security.sh DIR wrote: ca.pem,
                            # <role>_cert.pem, <role>_key.pem, governance.p7s, permissions_<role>.p7s
    plugin_dir: ""          # Cyclone's libdds_security_*.so; "": Debian's libddsc0debian
node:
  impairment: true          # link.delay_s, jitter_s, loss applied where each side receives
  wait_for_peer_s: 30.0     # [s] how long a node waits for the other side before it gives up
  replica_stop_after_s: 1.0 # [s] the replica stops once the master has been gone this long
  max_session_s: 3600.0     # [s] the replica stops after this long whatever happens
  realtime_priority: 0      # SCHED_FIFO priority of the node's threads, 1-99 (0: normal); needs
                            # root or CAP_SYS_NICE, else the summary's `realtime` says why not
  lock_memory: false        # mlockall: the loop takes no page fault
