// SPDX-License-Identifier: GPL-3.0-or-later
// Argon2id (libsodium) against hashes of the reference implementation, the
// legacy PBKDF2-HMAC-SHA256 against published vectors, and the stored forms.
#include "db/password_hash.h"
#include "db/users.h"

#include <gtest/gtest.h>

#include <stdexcept>

using namespace armrehab::db;

namespace {
QByteArray hex(const char* h) { return QByteArray::fromHex(h); }
PasswordHashLimits UserStoreParamsDefaultsProbe() { return UserStoreParams{}.passwordLimits; }
}  // namespace

// RFC 7914 (scrypt), section 11: PBKDF2-HMAC-SHA256 test vectors.
TEST(Pbkdf2, matches_rfc7914_vector_with_one_iteration) {
    EXPECT_EQ(pbkdf2HmacSha256("passwd", "salt", 1, 64),
              hex("55ac046e56e3089fec1691c22544b605f94185216dde0465e68b9d57c20dacbc"
                  "49ca9cccf179b645991664b39d77ef317c71b845b1e30bd509112041d3a19783"));
}

TEST(Pbkdf2, matches_rfc7914_vector_with_80000_iterations) {
    EXPECT_EQ(pbkdf2HmacSha256("Password", "NaCl", 80000, 64),
              hex("4ddcd8f60b98be21830cee5ef22701f9641a4418d04c0414aeff08876b34ab56"
                  "a1d425a1225833549adb841b51c9b3176a272bdebba1d078478f62b397f33c8d"));
}

// The widely published SHA-256 analogue of RFC 6070's vectors.
TEST(Pbkdf2, matches_published_vector_with_4096_iterations_and_a_long_key_over_block_size) {
    EXPECT_EQ(pbkdf2HmacSha256("password", "salt", 4096, 32),
              hex("c5e478d59288c841aa530db6845c4c8d962893a001ce4e11a4963873aa98134a"));
    // A password longer than the 64-byte HMAC block is hashed first (RFC 2104);
    // reference value from Python's hashlib.pbkdf2_hmac.
    const QByteArray longPassword(100, 'p');
    EXPECT_EQ(pbkdf2HmacSha256(longPassword, "salt", 2, 32),
              hex("7fb39a0c2291de62231e50ab5f6805b83bab97446d73dccf38114fb21c055427"));
}

TEST(Pbkdf2, rejects_nonpositive_iterations_and_bad_key_lengths) {
    EXPECT_THROW((void)pbkdf2HmacSha256("a", "b", 0, 32), std::invalid_argument);
    EXPECT_THROW((void)pbkdf2HmacSha256("a", "b", 1, 0), std::invalid_argument);
}

TEST(PasswordHash, production_limits_are_libsodium_interactive_and_at_least_owasp_minimum) {
    const PasswordHashLimits p = PasswordHashLimits::interactive();
    // OWASP Password Storage Cheat Sheet: Argon2id with at least 19 MiB and 2 passes.
    EXPECT_GE(p.memLimitBytes, 19u * 1024 * 1024);
    EXPECT_GE(p.opsLimit, 2u);
    EXPECT_EQ(UserStoreParamsDefaultsProbe(), p) << "UserStore must hash with the production limits by default";
}

TEST(PasswordHash, full_strength_hash_verifies_and_a_reference_implementation_hash_verifies) {
    // One real hash at the production limits (slow by design: the cost is the point).
    const QString password = QStringLiteral("pässwörd 李🙂");
    const QString encoded = hashPassword(password);
    EXPECT_TRUE(encoded.startsWith(QStringLiteral("$argon2id$v=19$m=65536,t=2,p=1$"))) << encoded.toStdString();
    EXPECT_TRUE(verifyPassword(password, encoded));
    EXPECT_FALSE(needsRehash(encoded, PasswordHashLimits::interactive()));
    // Written by the reference implementation (Debian's argon2 CLI):
    //   printf '%s' 'correct horse battery staple' | argon2 armrehab-prod-salt -id -t 2 -m 16 -p 1 -e
    const QString reference = QStringLiteral(
        "$argon2id$v=19$m=65536,t=2,p=1$YXJtcmVoYWItcHJvZC1zYWx0$p+PA8bZ1VU/yR/B5Njl2MlJjVAlnWtYKPF27CJt7K/c");
    EXPECT_TRUE(verifyPassword(QStringLiteral("correct horse battery staple"), reference));
    // (Wrong passwords are checked on the cheap hashes below: each check at
    // these limits costs a full hash.)
}

TEST(PasswordHash, low_cost_reference_hash_with_unicode_password_verifies) {
    //   printf '%s' 'pässwörd 李🙂' | argon2 armrehab-salt-16 -id -t 2 -m 6 -p 1 -e
    const QString reference =
        QStringLiteral("$argon2id$v=19$m=64,t=2,p=1$YXJtcmVoYWItc2FsdC0xNg$M3OJA2on14X2ANbA6TV6/XndJZlgqMFFs/bA1YqooAo");
    EXPECT_TRUE(verifyPassword(QStringLiteral("pässwörd 李🙂"), reference));
    EXPECT_FALSE(verifyPassword(QStringLiteral("passwörd 李🙂"), reference));
    EXPECT_EQ(hashScheme(reference), QStringLiteral("argon2id"));
    EXPECT_TRUE(needsRehash(reference, PasswordHashLimits::interactive())) << "64 KiB is below the production cost";
}

TEST(PasswordHash, stored_form_names_the_scheme_and_cost_and_salts_every_hash) {
    const PasswordHashLimits cheap = PasswordHashLimits::minimum();
    const QString a = hashPassword(QStringLiteral("correct horse"), cheap);
    const QString b = hashPassword(QStringLiteral("correct horse"), cheap);
    EXPECT_TRUE(a.startsWith(QStringLiteral("$argon2id$v=19$m=8,t=1,p=1$"))) << a.toStdString();
    EXPECT_NE(a, b) << "two hashes of one password must differ by their salt";
    EXPECT_FALSE(a.contains(QStringLiteral("correct horse")));
    EXPECT_TRUE(verifyPassword(QStringLiteral("correct horse"), a));
    EXPECT_TRUE(verifyPassword(QStringLiteral("correct horse"), b));
    EXPECT_FALSE(verifyPassword(QStringLiteral("correct horsf"), a));
    EXPECT_FALSE(verifyPassword(QString(), a));
    EXPECT_FALSE(needsRehash(a, cheap));
    EXPECT_TRUE(needsRehash(a, PasswordHashLimits::interactive()));
    EXPECT_THROW((void)hashPassword(QStringLiteral("x"), {0, cheap.memLimitBytes}), std::invalid_argument);
    EXPECT_THROW((void)hashPassword(QStringLiteral("x"), {1, 1024}), std::invalid_argument);
}

TEST(PasswordHash, legacy_pbkdf2_hashes_verify_and_always_need_a_rehash) {
    // The form written by the versions before Argon2id: key = PBKDF2(password, salt, 10, 32),
    // reference from Python: hashlib.pbkdf2_hmac('sha256', b'correct horse', b'0123456789abcdef', 10, 32).
    const QString legacy = QStringLiteral("pbkdf2-sha256$10$%1$%2")
                               .arg(QString::fromLatin1(QByteArray("0123456789abcdef").toBase64()),
                                    QString::fromLatin1(hex("28b5237ed28dfc1e0f91637cec041cd75b2f6e970ae199f8a0edba1f9dc36c17").toBase64()));
    EXPECT_EQ(hashScheme(legacy), QStringLiteral("pbkdf2-sha256"));
    EXPECT_EQ(hashIterations(legacy), 10);
    EXPECT_TRUE(verifyPassword(QStringLiteral("correct horse"), legacy));
    EXPECT_FALSE(verifyPassword(QStringLiteral("correct horsf"), legacy));
    EXPECT_TRUE(needsRehash(legacy, PasswordHashLimits::minimum()));
    EXPECT_TRUE(needsRehash(legacy, PasswordHashLimits::interactive()));
}

TEST(PasswordHash, malformed_stored_hashes_are_rejected_with_a_message) {
    for (const char* bad : {"", "plain", "md5$1$abc$def", "pbkdf2-sha256$0$c2FsdA==$a2V5",
                            "pbkdf2-sha256$x$c2FsdA==$a2V5", "pbkdf2-sha256$5$!!!$a2V5", "$argon2id$v=19$garbage",
                            "$argon2i$v=19$m=64,t=2,p=1$YXJtcmVoYWItc2FsdC0xNg$M3OJA2on14X2ANbA6TV6/XndJZlgqMFFs"}) {
        for (int which = 0; which < 2; ++which) {
            try {
                if (which == 0) {
                    (void)verifyPassword(QStringLiteral("x"), QString::fromLatin1(bad));
                } else {
                    (void)needsRehash(QString::fromLatin1(bad), PasswordHashLimits::minimum());
                }
                ADD_FAILURE() << "accepted " << bad;
            } catch (const std::invalid_argument& e) {
                EXPECT_NE(std::string(e.what()).find("expected"), std::string::npos) << e.what();
            }
        }
    }
}
