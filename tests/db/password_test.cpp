// SPDX-License-Identifier: GPL-3.0-or-later
// PBKDF2-HMAC-SHA256 against published vectors, and the stored hash format.
#include "db/password_hash.h"

#include <gtest/gtest.h>

#include <stdexcept>

using namespace armrehab::db;

namespace {
QByteArray hex(const char* h) { return QByteArray::fromHex(h); }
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

TEST(PasswordHash, production_default_is_at_least_600000_iterations) {
    EXPECT_GE(kDefaultPbkdf2Iterations, 600000);
}

TEST(PasswordHash, full_strength_hash_verifies_and_matches_an_independent_implementation) {
    // One real hash at the production count (slow by design).
    const QString password = QStringLiteral("pässwörd 李🙂");
    const QString encoded = hashPassword(password);
    EXPECT_EQ(hashIterations(encoded), kDefaultPbkdf2Iterations);
    EXPECT_TRUE(verifyPassword(password, encoded));
    EXPECT_FALSE(verifyPassword(QStringLiteral("pässwörd 李🙃"), encoded));
    // Reference: Python hashlib.pbkdf2_hmac('sha256', 'pässwörd 李🙂'.encode(), b'0123456789abcdef', 600000, 32).
    EXPECT_EQ(pbkdf2HmacSha256(password.toUtf8(), "0123456789abcdef", 600000, 32),
              hex("f42a912efb55bad0a543327d0fd462254390d144e5b4b518041bc631525a6f7c"));
}

TEST(PasswordHash, stored_form_names_the_scheme_and_count_and_salts_every_hash) {
    const QString a = hashPassword(QStringLiteral("correct horse"), 10);
    const QString b = hashPassword(QStringLiteral("correct horse"), 10);
    EXPECT_TRUE(a.startsWith(QStringLiteral("pbkdf2-sha256$10$"))) << a.toStdString();
    EXPECT_NE(a, b) << "two hashes of one password must differ by their salt";
    EXPECT_FALSE(a.contains(QStringLiteral("correct horse")));
    EXPECT_TRUE(verifyPassword(QStringLiteral("correct horse"), a));
    EXPECT_TRUE(verifyPassword(QStringLiteral("correct horse"), b));
    EXPECT_FALSE(verifyPassword(QStringLiteral("correct horsf"), a));
    EXPECT_FALSE(verifyPassword(QString(), a));
}

TEST(PasswordHash, malformed_stored_hashes_are_rejected_with_a_message) {
    for (const char* bad : {"", "plain", "md5$1$abc$def", "pbkdf2-sha256$0$c2FsdA==$a2V5",
                            "pbkdf2-sha256$x$c2FsdA==$a2V5", "pbkdf2-sha256$5$!!!$a2V5"}) {
        try {
            (void)verifyPassword(QStringLiteral("x"), QString::fromLatin1(bad));
            ADD_FAILURE() << "accepted " << bad;
        } catch (const std::invalid_argument& e) {
            EXPECT_NE(std::string(e.what()).find("expected"), std::string::npos) << e.what();
        }
    }
}
