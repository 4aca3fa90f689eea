// How a node joins the DDS network (section `dds` of a node's configuration): the domain, the
// network interface, the peers to discover by unicast, and the QoS the link's watchdogs rely on.
// Topic and type names follow the ROS 2 conventions (docs/network.md): topic `rt/<prefix>/<name>`,
// type `fictel::msg::dds_::Frame_`.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <fictel/math/param_table.h>

namespace fictel::net {

/// DDS Security (authentication, access control, encryption) with Cyclone's plugins: this
/// participant's files (absolute paths; scripts/make_test_security.sh writes a test set).
struct DdsSecurity {
  std::string identity_ca;     ///< the CA that signed every participant's identity (PEM)
  std::string certificate;     ///< this participant's identity certificate (PEM)
  std::string private_key;     ///< its private key (PEM)
  std::string permissions_ca;  ///< the CA that signed governance and permissions (PEM)
  std::string governance;      ///< the domain's rules, signed (S/MIME)
  std::string permissions;     ///< what this participant may publish and read, signed (S/MIME)
  /// Where libdds_security_{auth,ac,crypto}.so are; empty: Debian's libddsc0debian directory.
  std::string plugin_dir;
};

struct DdsConfig {
  std::uint64_t domain_id = 0;  ///< DDS domain [0, 232]
  /// Network interface by name or address ("lo", "eth0", "10.0.0.2"); empty: Cyclone's choice.
  std::string interface;
  /// Unicast discovery: the other host's addresses. Empty: multicast discovery.
  std::vector<std::string> peers;
  std::string topic_prefix = "fictel";  ///< topics rt/<prefix>/command and rt/<prefix>/feedback
  /// Liveliness lease of each writer [s]: a reader that hears nothing from its writer for this long
  /// reports the peer lost (feeds the replica's watchdog).
  double liveliness_lease_s = 0.2;
  bool secure = false;  ///< join with DDS Security (`security` must name every file)
  DdsSecurity security;
};

/// Section `dds` (math/param_table.h); `interface` (may be empty) and `peers` (a list) are read
/// by the caller.
template <class P, class V>
requires params::Describes<P, DdsConfig>
void describeParams(P& p, V& v) {
  v(p.domain_id, {"domain_id", "", {0.0, 232.0, false, false}, "DDS domain id"});
  v(p.topic_prefix, {"topic_prefix", "", {}, "topics rt/<prefix>/command, rt/<prefix>/feedback"});
  v(p.liveliness_lease_s, {"liveliness_lease_s",
                           "s",
                           {1e-3, 60.0, false, false},
                           "a writer silent this long is reported lost"});
}

/// "" when the configuration is usable, else the reason naming the field (dds.<field>); with
/// `secure`, every security file must exist and the plugins be found.
std::string validate(const DdsConfig& c);

/// The directory of Cyclone's security plugins for `s` ("" when none is found).
std::string securityPluginDir(const DdsSecurity& s);

/// The Cyclone DDS XML configuration of `c` (interface, multicast off when peers are given,
/// the peers); every value XML-escaped.
std::string cycloneXml(const DdsConfig& c);

}  // namespace fictel::net
