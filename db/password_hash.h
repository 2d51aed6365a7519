// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Password hashing: PBKDF2-HMAC-SHA256 (RFC 8018) over Qt's SHA-256, with
// the OWASP 2023 minimum of 600 000 iterations by default. Stored form:
//   pbkdf2-sha256$<iterations>$<salt, base64>$<derived key, base64>
// so the iteration count can be raised later without invalidating old hashes.

#include <QByteArray>
#include <QString>

namespace armrehab::db {

/// Production iteration count (OWASP Password Storage Cheat Sheet, 2023).
inline constexpr int kDefaultPbkdf2Iterations = 600'000;

/// PBKDF2 with HMAC-SHA256. `iterations` ≥ 1, `keyBytes` 1..1024.
/// @throws std::invalid_argument "expected ..., got ..." otherwise.
QByteArray pbkdf2HmacSha256(const QByteArray& password, const QByteArray& salt, int iterations, int keyBytes);

/// Hashes `password` (UTF-8) with a fresh 16-byte random salt (system CSPRNG)
/// and a 32-byte key. @throws std::invalid_argument for iterations < 1.
QString hashPassword(const QString& password, int iterations = kDefaultPbkdf2Iterations);

/// True when `password` matches `encoded` (constant-time comparison).
/// @throws std::invalid_argument when `encoded` is not in the stored form.
bool verifyPassword(const QString& password, const QString& encoded);

/// The iteration count inside `encoded`. @throws std::invalid_argument if malformed.
int hashIterations(const QString& encoded);

}  // namespace armrehab::db
