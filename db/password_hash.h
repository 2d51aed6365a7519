// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Password hashing through libsodium. New hashes are Argon2id
// (crypto_pwhash_str, OWASP's first choice), stored in libsodium's own form
//   $argon2id$v=19$m=<KiB>,t=<passes>,p=1$<salt>$<hash>
// which carries its cost, so the limits can be raised later. Hashes written by
// earlier versions, PBKDF2-HMAC-SHA256 (RFC 8018) in the form
//   pbkdf2-sha256$<iterations>$<salt, base64>$<derived key, base64>
// still verify (HMAC from libsodium); UserStore re-hashes them with Argon2id
// at the next successful log-in (needsRehash()).

#include <QByteArray>
#include <QString>

#include <cstddef>

namespace armrehab::db {

/// Cost of an Argon2id hash: passes over memory and memory in bytes.
struct PasswordHashLimits {
    unsigned long long opsLimit = 0;
    std::size_t memLimitBytes = 0;

    /// libsodium's INTERACTIVE limits (2 passes, 64 MiB): the production
    /// setting for a log-in (measured in docs/database.md).
    static PasswordHashLimits interactive();
    /// libsodium's MODERATE limits (3 passes, 256 MiB): about 5x the time.
    static PasswordHashLimits moderate();
    /// libsodium's minimum (1 pass, 8 KiB): for tests only, never for accounts.
    static PasswordHashLimits minimum();

    bool operator==(const PasswordHashLimits&) const = default;
};

/// Iteration count of the legacy PBKDF2 hashes (OWASP 2023), kept for tests of
/// the legacy form; new hashes are Argon2id.
inline constexpr int kDefaultPbkdf2Iterations = 600'000;

/// PBKDF2 with HMAC-SHA256 (libsodium's HMAC). Verifies the legacy form; not
/// used for new hashes. `iterations` ≥ 1, `keyBytes` 1..1024.
/// @throws std::invalid_argument "expected ..., got ..." otherwise.
QByteArray pbkdf2HmacSha256(const QByteArray& password, const QByteArray& salt, int iterations, int keyBytes);

/// Argon2id hash of `password` (UTF-8) with a fresh random salt, in
/// libsodium's string form. @throws std::invalid_argument for limits below
/// libsodium's minimum, std::runtime_error when the memory is not available.
QString hashPassword(const QString& password, PasswordHashLimits limits = PasswordHashLimits::interactive());

/// True when `password` matches `encoded` (Argon2id or legacy PBKDF2;
/// constant-time comparison). @throws std::invalid_argument when `encoded` is
/// in neither form.
bool verifyPassword(const QString& password, const QString& encoded);

/// True when `encoded` should be replaced by a new hash with `limits`: a
/// legacy PBKDF2 hash, or Argon2id with other limits.
/// @throws std::invalid_argument when `encoded` is in neither form.
bool needsRehash(const QString& encoded, PasswordHashLimits limits);

/// "argon2id" or "pbkdf2-sha256". @throws std::invalid_argument otherwise.
QString hashScheme(const QString& encoded);

/// The iteration count inside a legacy PBKDF2 hash.
/// @throws std::invalid_argument if it is not one.
int hashIterations(const QString& encoded);

}  // namespace armrehab::db
