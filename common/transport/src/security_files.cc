#include "trackgym/common/security_files.h"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <stdexcept>

#include "trackgym/common/durable_file.h"
#include "trackgym/common/topics.h"

namespace trackgym {
namespace {

namespace fs = std::filesystem;

struct TopicGrants {
  std::vector<std::string> publish;
  std::vector<std::string> subscribe;
};

TopicGrants GrantsOf(SecurityRole role) {
  using namespace topics;
  switch (role) {
    case SecurityRole::kReplay:
      return {{kSampleBatches.name, kExperienceAcks.name, kStatus.name}, {kExperience.name, kSampleRequests.name, kPriorityUpdates.name}};
    case SecurityRole::kLearner:
      return {{kWeights.name, kCurriculum.name, kSampleRequests.name, kPriorityUpdates.name, kStatus.name},
              {kSampleBatches.name, kEpisodeResults.name}};
    case SecurityRole::kActor:
      return {{kExperience.name, kEpisodeResults.name, kStatus.name}, {kWeights.name, kCurriculum.name, kExperienceAcks.name}};
    case SecurityRole::kLauncher:
      return {{kRunInvitation.name, kJoinRequests.name, kJoinGrants.name},
              {kStatus.name, kRunInvitation.name, kJoinRequests.name, kJoinGrants.name}};
    case SecurityRole::kTools:
      return {{}, {"*"}};
  }
  return {};
}

std::string TopicsXml(const char* element, const std::vector<std::string>& names) {
  if (names.empty()) return "";
  std::string xml = std::string("        <") + element + ">\n          <topics>\n";
  for (const auto& n : names) xml += "            <topic>" + n + "</topic>\n";
  // Every partition: the run's ("trackgym.run.<id>") and the default one (the lobby).
  xml += "          </topics>\n          <partitions>\n            <partition>*</partition>\n"
         "          </partitions>\n        </" + std::string(element) + ">\n";
  return xml;
}

// Runs openssl with `args`, its output appended to `log`; throws naming `step`.
void RunOpenssl(const std::vector<std::string>& args, const std::string& log, const std::string& step) {
  std::vector<char*> argv{const_cast<char*>("openssl")};
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error("certs: cannot fork for openssl: " + std::string(std::strerror(errno)));
  if (pid == 0) {
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
    if (fd >= 0) {
      ::dup2(fd, STDOUT_FILENO);
      ::dup2(fd, STDERR_FILENO);
    }
    ::execvp("openssl", argv.data());
    ::_exit(127);
  }
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    throw std::runtime_error("certs: openssl failed to " + step + " (exit " +
                             std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status)) +
                             (WIFEXITED(status) && WEXITSTATUS(status) == 127 ? ", is openssl installed?" : "") +
                             "; see " + log + ")");
  }
}

// Fast DDS reads "file://" followed by the path.
std::string FileUri(const fs::path& path) { return "file://" + fs::absolute(path).lexically_normal().string(); }

}  // namespace

const char* SecurityRoleName(SecurityRole role) {
  switch (role) {
    case SecurityRole::kReplay: return "replay";
    case SecurityRole::kLearner: return "learner";
    case SecurityRole::kActor: return "actor";
    case SecurityRole::kLauncher: return "launcher";
    case SecurityRole::kTools: return "tools";
  }
  return "tools";
}

std::vector<SecurityRole> AllSecurityRoles() {
  return {SecurityRole::kReplay, SecurityRole::kLearner, SecurityRole::kActor, SecurityRole::kLauncher,
          SecurityRole::kTools};
}

std::string GovernanceXml() {
  return R"(<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_governance.xsd">
  <domain_access_rules>
    <domain_rule>
      <domains>
        <id_range><min>0</min><max>232</max></id_range>
      </domains>
      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>
      <enable_join_access_control>true</enable_join_access_control>
      <discovery_protection_kind>ENCRYPT</discovery_protection_kind>
      <liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>
      <rtps_protection_kind>NONE</rtps_protection_kind>
      <topic_access_rules>
        <topic_rule>
          <topic_expression>*</topic_expression>
          <enable_discovery_protection>true</enable_discovery_protection>
          <enable_liveliness_protection>true</enable_liveliness_protection>
          <enable_read_access_control>true</enable_read_access_control>
          <enable_write_access_control>true</enable_write_access_control>
          <metadata_protection_kind>SIGN</metadata_protection_kind>
          <data_protection_kind>ENCRYPT</data_protection_kind>
        </topic_rule>
      </topic_access_rules>
    </domain_rule>
  </domain_access_rules>
</dds>
)";
}

std::string PermissionsXml(SecurityRole role) {
  const std::string name = SecurityRoleName(role);
  const TopicGrants grants = GrantsOf(role);
  return R"(<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_permissions.xsd">
  <permissions>
    <grant name="trackgym_)" + name + R"(">
      <subject_name>CN=)" + name + R"(,O=TrackGym</subject_name>
      <validity>
        <not_before>2020-01-01T00:00:00</not_before>
        <not_after>2100-01-01T00:00:00</not_after>
      </validity>
      <allow_rule>
        <domains>
          <id_range><min>0</min><max>232</max></id_range>
        </domains>
)" + TopicsXml("publish", grants.publish) + TopicsXml("subscribe", grants.subscribe) + R"(      </allow_rule>
      <default>DENY</default>
    </grant>
  </permissions>
</dds>
)";
}

void CreateSecurityFiles(const std::string& dir_name, int days) {
  const fs::path dir(dir_name);
  fs::create_directories(dir);
  const std::string log = (dir / "openssl.log").string();
  const auto at = [&](const std::string& file) { return (dir / file).string(); };
  const std::string validity = std::to_string(days);
  RunOpenssl({"ecparam", "-name", "prime256v1", "-genkey", "-noout", "-out", at("ca.key.pem")}, log, "make the CA key");
  RunOpenssl({"req", "-x509", "-new", "-sha256", "-key", at("ca.key.pem"), "-out", at("ca.cert.pem"), "-days", validity,
              "-subj", "/O=TrackGym/CN=TrackGym CA"},
             log, "make the CA certificate");
  const auto sign = [&](const std::string& xml, const std::string& out, const std::string& what) {
    const std::string source = at(out + ".xml");
    if (Status s = ReplaceFileAtomically(source, xml); !s.ok()) throw std::runtime_error("certs: " + s.message());
    RunOpenssl({"smime", "-sign", "-text", "-in", source, "-out", at(out + ".p7s"), "-signer", at("ca.cert.pem"),
                "-inkey", at("ca.key.pem")},
               log, "sign " + what);
  };
  sign(GovernanceXml(), "governance", "the governance document");
  for (SecurityRole role : AllSecurityRoles()) {
    const std::string name = SecurityRoleName(role);
    RunOpenssl({"ecparam", "-name", "prime256v1", "-genkey", "-noout", "-out", at(name + ".key.pem")}, log,
               "make the " + name + " key");
    RunOpenssl({"req", "-new", "-sha256", "-key", at(name + ".key.pem"), "-out", at(name + ".csr"), "-subj",
                "/O=TrackGym/CN=" + name},
               log, "make the " + name + " certificate request");
    RunOpenssl({"x509", "-req", "-sha256", "-in", at(name + ".csr"), "-CA", at("ca.cert.pem"), "-CAkey",
                at("ca.key.pem"), "-CAcreateserial", "-out", at(name + ".cert.pem"), "-days", validity},
               log, "sign the " + name + " certificate");
    fs::remove(at(name + ".csr"));
    sign(PermissionsXml(role), name + ".permissions", "the " + name + " permissions");
  }
  for (const auto& entry : fs::directory_iterator(dir)) {
    const std::string file = entry.path().filename().string();
    if (file.size() > 8 && file.compare(file.size() - 8, 8, ".key.pem") == 0) {
      fs::permissions(entry.path(), fs::perms::owner_read | fs::perms::owner_write, fs::perm_options::replace);
    }
  }
}

std::vector<std::pair<std::string, std::string>> SecurityProperties(const std::string& dir_name, SecurityRole role) {
  const fs::path dir(dir_name);
  const std::string name = SecurityRoleName(role);
  for (const std::string& file : {std::string("ca.cert.pem"), std::string("governance.p7s"), name + ".cert.pem",
                                  name + ".key.pem", name + ".permissions.p7s"}) {
    if (!fs::is_regular_file(dir / file)) {
      throw std::runtime_error("transport.security.dir: " + (dir / file).string() +
                               " is missing (make the files with trackgym certs init " + dir_name + ")");
    }
  }
  const std::string pki = "dds.sec.auth.builtin.PKI-DH.";
  const std::string access = "dds.sec.access.builtin.Access-Permissions.";
  return {{"dds.sec.auth.plugin", "builtin.PKI-DH"},
          {pki + "identity_ca", FileUri(dir / "ca.cert.pem")},
          {pki + "identity_certificate", FileUri(dir / (name + ".cert.pem"))},
          {pki + "private_key", FileUri(dir / (name + ".key.pem"))},
          {"dds.sec.access.plugin", "builtin.Access-Permissions"},
          {access + "permissions_ca", FileUri(dir / "ca.cert.pem")},
          {access + "governance", FileUri(dir / "governance.p7s")},
          {access + "permissions", FileUri(dir / (name + ".permissions.p7s"))},
          {"dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC"}};
}

}  // namespace trackgym
