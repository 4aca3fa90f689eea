#include <string>

#include <gtest/gtest.h>

#include <fictel/net/dds_config.h>

namespace fictel::net {
namespace {

TEST(DdsConfig, DefaultsAreValid) {
  EXPECT_EQ(validate(DdsConfig{}), "");
}

TEST(DdsConfig, BadFieldsAreNamed) {
  DdsConfig c;
  c.domain_id = 233;
  EXPECT_NE(validate(c).find("dds.domain_id"), std::string::npos);
  c = {};
  c.interface = "eth0\"/><Inject";
  EXPECT_NE(validate(c).find("dds.interface"), std::string::npos);
  c = {};
  c.peers = {"10.0.0.2", "host with space"};
  EXPECT_NE(validate(c).find("dds.peers[1]"), std::string::npos);
  c = {};
  c.topic_prefix = "/fictel";
  EXPECT_NE(validate(c).find("dds.topic_prefix"), std::string::npos);
  c.topic_prefix = "";
  EXPECT_NE(validate(c).find("dds.topic_prefix"), std::string::npos);
  c = {};
  c.liveliness_lease_s = 0.0;
  EXPECT_NE(validate(c).find("dds.liveliness_lease_s"), std::string::npos);
}

TEST(DdsConfig, XmlNamesTheInterfaceAndThePeersAndTurnsMulticastOffForPeers) {
  DdsConfig c;
  c.interface = "10.0.0.1";
  c.peers = {"10.0.0.2", "replica-host"};
  const std::string xml = cycloneXml(c);
  EXPECT_NE(xml.find("<NetworkInterface address=\"10.0.0.1\"/>"), std::string::npos) << xml;
  EXPECT_NE(xml.find("<AllowMulticast>false</AllowMulticast>"), std::string::npos) << xml;
  EXPECT_NE(xml.find("<Peer address=\"10.0.0.2\"/><Peer address=\"replica-host\"/>"),
            std::string::npos)
      << xml;
  c = {};
  c.interface = "lo";
  const std::string by_name = cycloneXml(c);
  EXPECT_NE(by_name.find("<NetworkInterface name=\"lo\"/>"), std::string::npos) << by_name;
  EXPECT_EQ(by_name.find("AllowMulticast"), std::string::npos) << by_name;
}

}  // namespace
}  // namespace fictel::net
