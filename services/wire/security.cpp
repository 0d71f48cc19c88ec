#include "security.hpp"

#include <dds/dds.h>

#include <cstdlib>
#include <filesystem>
#include <map>
#include <mutex>
#include <stdexcept>

#include "dds_check.hpp"
#include "srlv/core/error.hpp"

namespace srlv::wire {
namespace {

// The folder of use_security(). A global because the command-line edge (service_arguments.hpp) sets
// it for the whole process, before and apart from the Buses that read it.
std::string& security_directory() {
  static std::string dir;
  return dir;
}

// "file:/absolute/path" of a file of the security folder, which must exist.
std::string security_file(const std::string& dir, const std::string& leaf) {
  std::error_code error;
  const auto path = std::filesystem::absolute(std::filesystem::path(dir) / leaf, error);
  if (error || !std::filesystem::is_regular_file(path))
    throw InputError("--security " + dir + ": no " + leaf + " (deploy/security/make-security.sh makes it)");
  return "file:" + path.string();
}

// The secured domains of this process, made once, each with a participant of its own that keeps it
// to the process's exit (then deleted, before the library's own teardown). Cyclone 0.10.2 needs both:
// a domain deleted with a Bus takes the other Buses' participants along (a study's first campaign to
// end cut the others off), and once the last participant of a secured domain is gone, a new one
// fails in the security plugin ("get_identity_token: Invalid handle": a sweep's second campaign).
std::mutex secured_domains_mutex;
std::map<int, dds_entity_t>& secured_domains() {
  static std::map<int, dds_entity_t> domains;
  return domains;
}

void delete_secured_domains() {
  std::lock_guard lock(secured_domains_mutex);
  for (const auto& [id, domain] : secured_domains()) dds_delete(domain);
  secured_domains().clear();
}

}  // namespace

void use_security(const std::string& dir) {
  for (const char* leaf : {"ca.pem", "governance.p7s", "permissions.p7s"}) security_file(dir, leaf);
  security_directory() = dir;
}

const std::string& security_dir() { return security_directory(); }

std::string secure_config(const std::string& dir, const std::string& identity, const char* uri) {
  const std::string ca = security_file(dir, "ca.pem");
  const std::string block = "<CycloneDDS><Domain id=\"any\"><Security><Authentication><IdentityCA>" + ca +
                            "</IdentityCA><IdentityCertificate>" + security_file(dir, identity + ".pem") +
                            "</IdentityCertificate><PrivateKey>" + security_file(dir, identity + "_key.pem") +
                            "</PrivateKey></Authentication><AccessControl><PermissionsCA>" + ca +
                            "</PermissionsCA><Governance>" + security_file(dir, "governance.p7s") +
                            "</Governance><Permissions>" + security_file(dir, "permissions.p7s") +
                            "</Permissions></AccessControl><Cryptographic/></Security></Domain></CycloneDDS>";
  return uri && *uri ? std::string(uri) + "," + block : block;
}

void join_secured_domain(int domain, const std::string& identity) {
  std::lock_guard lock(secured_domains_mutex);
  auto& domains = secured_domains();
  if (domains.count(domain)) return;
  const std::string config = secure_config(security_dir(), identity, std::getenv("CYCLONEDDS_URI"));
  const auto id = static_cast<dds_domainid_t>(domain);
  const dds_entity_t d = check(dds_create_domain(id, config.c_str()), "create_domain (DDS Security)");
  if (const dds_entity_t keeper = dds_create_participant(id, nullptr, nullptr); keeper < 0) {
    dds_delete(d);
    check(keeper, "create_participant (DDS Security)");
  }
  if (domains.empty()) std::atexit(delete_secured_domains);
  domains[domain] = d;
}

}  // namespace srlv::wire
