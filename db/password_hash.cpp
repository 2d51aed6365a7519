// SPDX-License-Identifier: GPL-3.0-or-later
#include "db/password_hash.h"

#include <QStringList>

#include <sodium.h>

#include <algorithm>
#include <array>
#include <stdexcept>
#include <string>

namespace armrehab::db {
namespace {

const QString kLegacyScheme = QStringLiteral("pbkdf2-sha256");
const QString kArgonPrefix = QStringLiteral("$argon2id$");

void ensureSodium() {
    // sodium_init() is idempotent and thread-safe; it seeds the CSPRNG.
    static const int status = sodium_init();
    if (status < 0) throw std::runtime_error("libsodium: initialisation failed");
}

struct Legacy {
    int iterations;
    QByteArray salt;
    QByteArray key;
};

std::invalid_argument malformed(const QString& encoded, const char* expected) {
    return std::invalid_argument(std::string("password hash: expected ") + expected + ", got '" +
                                 encoded.left(40).toStdString() + "'");
}

Legacy parseLegacy(const QString& encoded) {
    const QStringList parts = encoded.split(QLatin1Char('$'));
    if (parts.size() != 4 || parts[0] != kLegacyScheme) throw malformed(encoded, "pbkdf2-sha256$ITERATIONS$SALT$KEY");
    bool ok = false;
    const int iterations = parts[1].toInt(&ok);
    if (!ok || iterations < 1) throw malformed(encoded, "a positive iteration count");
    const auto salt = QByteArray::fromBase64Encoding(parts[2].toLatin1(), QByteArray::AbortOnBase64DecodingErrors);
    const auto key = QByteArray::fromBase64Encoding(parts[3].toLatin1(), QByteArray::AbortOnBase64DecodingErrors);
    if (!salt || !key || salt.decoded.isEmpty() || key.decoded.isEmpty()) throw malformed(encoded, "base64 salt and key");
    return {iterations, salt.decoded, key.decoded};
}

bool isArgon2id(const QString& encoded) { return encoded.startsWith(kArgonPrefix); }

/// libsodium's verdict on an Argon2id string against `limits`: 0 current,
/// 1 other limits. @throws std::invalid_argument when the string is malformed.
int argonRehashStatus(const QString& encoded, PasswordHashLimits limits) {
    ensureSodium();
    const QByteArray s = encoded.toLatin1();
    const int status = crypto_pwhash_str_needs_rehash(s.constData(), limits.opsLimit, limits.memLimitBytes);
    if (status < 0) throw malformed(encoded, "$argon2id$v=19$m=KIB,t=PASSES,p=1$SALT$HASH");
    return status;
}

}  // namespace

PasswordHashLimits PasswordHashLimits::interactive() {
    return {crypto_pwhash_OPSLIMIT_INTERACTIVE, crypto_pwhash_MEMLIMIT_INTERACTIVE};
}
PasswordHashLimits PasswordHashLimits::moderate() {
    return {crypto_pwhash_OPSLIMIT_MODERATE, crypto_pwhash_MEMLIMIT_MODERATE};
}
PasswordHashLimits PasswordHashLimits::minimum() {
    return {crypto_pwhash_argon2id_OPSLIMIT_MIN, crypto_pwhash_argon2id_MEMLIMIT_MIN};
}

QByteArray pbkdf2HmacSha256(const QByteArray& password, const QByteArray& salt, int iterations, int keyBytes) {
    if (iterations < 1) {
        throw std::invalid_argument("PBKDF2: expected iterations >= 1, got " + std::to_string(iterations));
    }
    if (keyBytes < 1 || keyBytes > 1024) {
        throw std::invalid_argument("PBKDF2: expected a key length of 1..1024 bytes, got " + std::to_string(keyBytes));
    }
    ensureSodium();
    constexpr std::size_t kDigest = crypto_auth_hmacsha256_BYTES;
    // The key's inner and outer pads are hashed once; every HMAC below starts
    // from a copy of that state (RFC 8018 section 5.2, with libsodium's HMAC).
    crypto_auth_hmacsha256_state keyed;
    crypto_auth_hmacsha256_init(&keyed, reinterpret_cast<const unsigned char*>(password.constData()),
                                static_cast<std::size_t>(password.size()));
    QByteArray derived;
    derived.reserve(keyBytes);
    std::array<unsigned char, kDigest> u{};
    std::array<unsigned char, kDigest> t{};
    for (quint32 block = 1; derived.size() < keyBytes; ++block) {
        const std::array<unsigned char, 4> index{static_cast<unsigned char>(block >> 24),
                                                 static_cast<unsigned char>(block >> 16),
                                                 static_cast<unsigned char>(block >> 8),
                                                 static_cast<unsigned char>(block)};
        crypto_auth_hmacsha256_state st = keyed;
        crypto_auth_hmacsha256_update(&st, reinterpret_cast<const unsigned char*>(salt.constData()),
                                      static_cast<unsigned long long>(salt.size()));
        crypto_auth_hmacsha256_update(&st, index.data(), index.size());
        crypto_auth_hmacsha256_final(&st, u.data());
        t = u;
        for (int i = 1; i < iterations; ++i) {
            st = keyed;
            crypto_auth_hmacsha256_update(&st, u.data(), u.size());
            crypto_auth_hmacsha256_final(&st, u.data());
            for (std::size_t j = 0; j < kDigest; ++j) t[j] ^= u[j];
        }
        const qsizetype take = std::min<qsizetype>(static_cast<qsizetype>(kDigest), keyBytes - derived.size());
        derived.append(reinterpret_cast<const char*>(t.data()), take);
    }
    sodium_memzero(&keyed, sizeof keyed);
    sodium_memzero(u.data(), u.size());
    sodium_memzero(t.data(), t.size());
    return derived;
}

QString hashPassword(const QString& password, PasswordHashLimits limits) {
    ensureSodium();
    const PasswordHashLimits lowest = PasswordHashLimits::minimum();
    if (limits.opsLimit < lowest.opsLimit || limits.memLimitBytes < lowest.memLimitBytes) {
        throw std::invalid_argument("Argon2id: expected at least " + std::to_string(lowest.opsLimit) + " pass(es) and " +
                                    std::to_string(lowest.memLimitBytes) + " bytes, got " +
                                    std::to_string(limits.opsLimit) + " and " + std::to_string(limits.memLimitBytes));
    }
    QByteArray utf8 = password.toUtf8();
    std::array<char, crypto_pwhash_STRBYTES> out{};
    const int status = crypto_pwhash_str_alg(out.data(), utf8.constData(), static_cast<unsigned long long>(utf8.size()),
                                             limits.opsLimit, limits.memLimitBytes, crypto_pwhash_ALG_ARGON2ID13);
    sodium_memzero(utf8.data(), static_cast<std::size_t>(utf8.size()));
    if (status != 0) {
        throw std::runtime_error("Argon2id: expected " + std::to_string(limits.memLimitBytes / 1024) +
                                 " KiB of memory for the password hash, got an allocation failure");
    }
    return QString::fromLatin1(out.data());
}

bool verifyPassword(const QString& password, const QString& encoded) {
    ensureSodium();
    QByteArray utf8 = password.toUtf8();
    bool match = false;
    if (isArgon2id(encoded)) {
        (void)argonRehashStatus(encoded, PasswordHashLimits::interactive());  // throws when malformed
        const QByteArray stored = encoded.toLatin1();
        match = crypto_pwhash_str_verify(stored.constData(), utf8.constData(),
                                         static_cast<unsigned long long>(utf8.size())) == 0;
    } else {
        const Legacy p = parseLegacy(encoded);
        const QByteArray key = pbkdf2HmacSha256(utf8, p.salt, p.iterations, static_cast<int>(p.key.size()));
        match = sodium_memcmp(key.constData(), p.key.constData(), static_cast<std::size_t>(key.size())) == 0;
    }
    sodium_memzero(utf8.data(), static_cast<std::size_t>(utf8.size()));
    return match;
}

bool needsRehash(const QString& encoded, PasswordHashLimits limits) {
    if (isArgon2id(encoded)) return argonRehashStatus(encoded, limits) != 0;
    (void)parseLegacy(encoded);  // throws when malformed
    return true;
}

QString hashScheme(const QString& encoded) {
    if (isArgon2id(encoded)) {
        (void)argonRehashStatus(encoded, PasswordHashLimits::interactive());
        return QStringLiteral("argon2id");
    }
    (void)parseLegacy(encoded);
    return kLegacyScheme;
}

int hashIterations(const QString& encoded) { return parseLegacy(encoded).iterations; }

}  // namespace armrehab::db
