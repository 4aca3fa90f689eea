#include <algorithm>
#include <array>
#include <cctype>
#include <filesystem>
#include <system_error>

#include <fictel/net/dds_config.h>

namespace fictel::net {
namespace {

// What Cyclone takes in an interface name, an address or a host name: letters, digits and
// . - _ : % (IPv6 scopes). Anything else is refused rather than escaped into a surprise.
bool plainToken(const std::string& s) {
  return !s.empty() && s.size() <= 253 && std::all_of(s.begin(), s.end(), [](unsigned char ch) {
    return std::isalnum(ch) != 0 || ch == '.' || ch == '-' || ch == '_' || ch == ':' || ch == '%';
  });
}

bool looksLikeAddress(const std::string& s) {
  return std::all_of(
             s.begin(), s.end(),
             [](unsigned char ch) { return std::isxdigit(ch) != 0 || ch == '.' || ch == ':'; }) &&
         (s.find('.') != std::string::npos || s.find(':') != std::string::npos);
}

std::string escaped(const std::string& s) {
  std::string out;
  for (char ch : s) {
    switch (ch) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        out += ch;
    }
  }
  return out;
}

bool isFile(const std::string& path) {
  std::error_code ec;
  return !path.empty() && std::filesystem::is_regular_file(path, ec);
}

constexpr std::array<const char*, 3> kPlugins = {"auth", "ac", "crypto"};

std::string pluginPath(const std::string& dir, const char* which) {
  return dir + "/libdds_security_" + which + ".so";
}

}  // namespace

std::string securityPluginDir(const DdsSecurity& s) {
  const std::array<std::string, 3> candidates = {
      s.plugin_dir, "/usr/lib/x86_64-linux-gnu/libddsc0debian", "/usr/lib/libddsc0debian"};
  for (const std::string& dir : candidates) {
    if (dir.empty()) continue;
    if (std::all_of(kPlugins.begin(), kPlugins.end(),
                    [&](const char* p) { return isFile(pluginPath(dir, p)); })) {
      return dir;
    }
    if (dir == s.plugin_dir) return "";  // named explicitly: no fallback
  }
  return "";
}

std::string validate(const DdsConfig& c) {
  if (c.domain_id > 232) {
    return "dds.domain_id (" + std::to_string(c.domain_id) + ") must be in [0, 232]";
  }
  if (!c.interface.empty() && !plainToken(c.interface)) {
    return "dds.interface ('" + c.interface + "') must be an interface name or an address";
  }
  for (std::size_t i = 0; i < c.peers.size(); ++i) {
    if (!plainToken(c.peers[i])) {
      return "dds.peers[" + std::to_string(i) + "] ('" + c.peers[i] +
             "') must be a host name or an address";
    }
  }
  const bool prefix_ok = !c.topic_prefix.empty() && c.topic_prefix.size() <= 64 &&
                         std::all_of(c.topic_prefix.begin(), c.topic_prefix.end(),
                                     [](unsigned char ch) {
                                       return std::isalnum(ch) != 0 || ch == '_' || ch == '/';
                                     }) &&
                         c.topic_prefix.front() != '/' && c.topic_prefix.back() != '/';
  if (!prefix_ok) {
    return "dds.topic_prefix ('" + c.topic_prefix +
           "') must be 1-64 letters, digits, '_' or inner '/' (a ROS 2 namespace)";
  }
  if (!(c.liveliness_lease_s >= 1e-3 && c.liveliness_lease_s <= 60.0)) {
    return "dds.liveliness_lease_s (" + std::to_string(c.liveliness_lease_s) +
           ") must be in [0.001, 60]";
  }
  if (c.secure) {
    const DdsSecurity& s = c.security;
    const std::pair<const char*, const std::string*> files[] = {
        {"identity_ca", &s.identity_ca}, {"certificate", &s.certificate},
        {"private_key", &s.private_key}, {"permissions_ca", &s.permissions_ca},
        {"governance", &s.governance},   {"permissions", &s.permissions}};
    for (const auto& [key, path] : files) {
      if (!isFile(*path)) {
        return std::string("dds.security.") + key + " ('" + *path + "') names no file";
      }
    }
    if (securityPluginDir(s).empty()) {
      return "dds.security.plugin_dir ('" + s.plugin_dir +
             "'): Cyclone's security plugins (libdds_security_auth.so, _ac, _crypto) not found";
    }
  }
  return {};
}

std::string cycloneXml(const DdsConfig& c) {
  std::string xml = "<General>";
  if (!c.interface.empty()) {
    xml += "<Interfaces><NetworkInterface ";
    xml += looksLikeAddress(c.interface) ? "address" : "name";
    xml += "=\"" + escaped(c.interface) + "\"/></Interfaces>";
  }
  // Unicast discovery to the listed peers: multicast is often filtered between hosts.
  if (!c.peers.empty()) xml += "<AllowMulticast>false</AllowMulticast>";
  xml += "</General><Discovery><ParticipantIndex>auto</ParticipantIndex>";
  // Room for the nodes and tests of one host (each participant takes an index).
  xml += "<MaxAutoParticipantIndex>60</MaxAutoParticipantIndex>";
  if (!c.peers.empty()) {
    xml += "<Peers>";
    for (const std::string& p : c.peers) xml += "<Peer address=\"" + escaped(p) + "\"/>";
    xml += "</Peers>";
  }
  xml += "</Discovery>";
  if (c.secure) {
    const DdsSecurity& s = c.security;
    const std::string dir = securityPluginDir(s);
    const auto library = [&](const char* which, const char* init, const char* fini) {
      return "<Library path=\"" + escaped(pluginPath(dir, which)) + "\" initFunction=\"" + init +
             "\" finalizeFunction=\"" + fini + "\"/>";
    };
    const auto file = [](const std::string& path) { return "file:" + escaped(path); };
    xml += "<Security><Authentication>" +
           library("auth", "init_authentication", "finalize_authentication") + "<IdentityCA>" +
           file(s.identity_ca) + "</IdentityCA><IdentityCertificate>" + file(s.certificate) +
           "</IdentityCertificate><PrivateKey>" + file(s.private_key) +
           "</PrivateKey></Authentication><AccessControl>" +
           library("ac", "init_access_control", "finalize_access_control") + "<PermissionsCA>" +
           file(s.permissions_ca) + "</PermissionsCA><Governance>" + file(s.governance) +
           "</Governance><Permissions>" + file(s.permissions) +
           "</Permissions></AccessControl><Cryptographic>" +
           library("crypto", "init_crypto", "finalize_crypto") + "</Cryptographic></Security>";
  }
  return xml;
}

}  // namespace fictel::net
