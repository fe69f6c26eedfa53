#pragma once
// A secure TrackGym domain: the identities and documents DDS Security's
// builtin plugins need (PKI-DH authentication, Access-Permissions access
// control, AES-GCM-GMAC encryption), as `trackgym certs init DIR` writes them:
//
//   DIR/ca.cert.pem, DIR/ca.key.pem    the CA of identities and permissions
//   DIR/governance.p7s                 the domain's rules, signed by the CA
//   DIR/<role>.cert.pem, .key.pem      one identity per role, signed by the CA
//   DIR/<role>.permissions.p7s         what that role may publish and read
//
// With transport.security.dir set, every participant authenticates with its
// role's identity; one without an identity from the CA discovers nothing,
// and a role may create only the writers and readers its permissions list:
// actors publish experience and episode results and read weights and the
// curriculum; only the learner publishes weights and asks for samples;
// tools only read. Everything of every topic is encrypted.

#include <string>
#include <utility>
#include <vector>

namespace trackgym {

enum class SecurityRole { kReplay, kLearner, kActor, kLauncher, kTools };

const char* SecurityRoleName(SecurityRole role);  // "replay", "learner", ...
std::vector<SecurityRole> AllSecurityRoles();

// The documents, unsigned (XML as the DDS Security specification defines them).
std::string GovernanceXml();
std::string PermissionsXml(SecurityRole role);

// Writes every file above into `dir` (created; keys mode 0600) with the
// openssl command line tool: an ECDSA P-256 CA and identities valid for
// `days`. Throws std::runtime_error naming the step that failed (openssl's
// output is in DIR/openssl.log). Blocks for about a second.
void CreateSecurityFiles(const std::string& dir, int days = 3650);

// The Fast DDS participant properties that turn the builtin plugins on with
// `role`'s files in `dir`. Throws std::runtime_error naming a missing file.
std::vector<std::pair<std::string, std::string>> SecurityProperties(const std::string& dir, SecurityRole role);

}  // namespace trackgym
