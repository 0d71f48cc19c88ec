#pragma once
// DDS Security (deploy/security/make-security.sh), a setting of the whole process: the command line
// turns it on before any Bus exists (service_arguments.hpp), every Bus made later joins its domain
// with it, and a campaign hands the folder to the evaluator processes it starts. Cyclone DDS 0.10.2
// makes the secured domains process-wide too (see join_secured_domain).

#include <string>

namespace srlv::wire {

// Every Bus this process creates from now on authenticates with the identity of its role in `dir`
// (ca.pem, <role>.pem, <role>_key.pem, governance.p7s, permissions.p7s): its domain is created with
// CYCLONEDDS_URI plus a Security block. Throws InputError when a file is missing.
// security_dir() is "" until then; evaluator processes started by a campaign get it as their --security.
void use_security(const std::string& dir);
const std::string& security_dir();

// The Cyclone DDS configuration of a participant secured with `dir` and the certificate of `identity`
// (coordinator, evaluator, monitor): `uri` (CYCLONEDDS_URI, a comma-separated list of files and XML
// fragments merged in order; null or empty: none) then the Security block. Throws
// std::invalid_argument when a file is missing.
std::string secure_config(const std::string& dir, const std::string& identity, const char* uri);

// Creates `domain` with the Security block of security_dir() and `identity`, once per process and
// domain: a later call for the same domain (whatever its identity) finds it made. Throws
// std::runtime_error naming the failed DDS call.
void join_secured_domain(int domain, const std::string& identity);

}  // namespace srlv::wire
