// SPDX-License-Identifier: GPL-3.0-or-later
#include "db/password_hash.h"

#include <QCryptographicHash>
#include <QRandomGenerator>
#include <QStringList>

#include <array>
#include <cstring>
#include <stdexcept>
#include <string>

namespace armrehab::db {
namespace {

constexpr qsizetype kBlockBytes = 64;   // SHA-256 block
constexpr qsizetype kDigestBytes = 32;  // SHA-256 output
const QString kScheme = QStringLiteral("pbkdf2-sha256");

/// HMAC-SHA256 with the key pads computed once (RFC 2104).
class HmacSha256 {
public:
    explicit HmacSha256(const QByteArray& key) {
        QByteArray k = key;
        if (k.size() > kBlockBytes) k = QCryptographicHash::hash(k, QCryptographicHash::Sha256);
        k.resize(kBlockBytes, '\0');
        m_innerPad = k;
        m_outerPad = k;
        for (qsizetype i = 0; i < kBlockBytes; ++i) {
            m_innerPad[i] = static_cast<char>(k[i] ^ 0x36);
            m_outerPad[i] = static_cast<char>(k[i] ^ 0x5c);
        }
    }

    /// out = HMAC(key, message); `out` may alias nothing else.
    void compute(QByteArrayView message, std::array<char, kDigestBytes>& out) {
        m_inner.reset();
        m_inner.addData(m_innerPad);
        m_inner.addData(message);
        const QByteArrayView innerDigest = m_inner.resultView();
        m_outer.reset();
        m_outer.addData(m_outerPad);
        m_outer.addData(innerDigest);
        const QByteArrayView digest = m_outer.resultView();
        std::memcpy(out.data(), digest.data(), kDigestBytes);
    }

private:
    QByteArray m_innerPad;
    QByteArray m_outerPad;
    QCryptographicHash m_inner{QCryptographicHash::Sha256};
    QCryptographicHash m_outer{QCryptographicHash::Sha256};
};

struct Parsed {
    int iterations;
    QByteArray salt;
    QByteArray key;
};

Parsed parse(const QString& encoded) {
    const QStringList parts = encoded.split(QLatin1Char('$'));
    auto bad = [&](const char* what) {
        return std::invalid_argument(std::string("password hash: expected ") + what + ", got '" +
                                     encoded.left(40).toStdString() + "'");
    };
    if (parts.size() != 4 || parts[0] != kScheme) throw bad("pbkdf2-sha256$ITERATIONS$SALT$KEY");
    bool ok = false;
    const int iterations = parts[1].toInt(&ok);
    if (!ok || iterations < 1) throw bad("a positive iteration count");
    const auto salt = QByteArray::fromBase64Encoding(parts[2].toLatin1(), QByteArray::AbortOnBase64DecodingErrors);
    const auto key = QByteArray::fromBase64Encoding(parts[3].toLatin1(), QByteArray::AbortOnBase64DecodingErrors);
    if (!salt || !key || salt.decoded.isEmpty() || key.decoded.isEmpty()) throw bad("base64 salt and key");
    return {iterations, salt.decoded, key.decoded};
}

}  // namespace

QByteArray pbkdf2HmacSha256(const QByteArray& password, const QByteArray& salt, int iterations, int keyBytes) {
    if (iterations < 1) {
        throw std::invalid_argument("PBKDF2: expected iterations >= 1, got " + std::to_string(iterations));
    }
    if (keyBytes < 1 || keyBytes > 1024) {
        throw std::invalid_argument("PBKDF2: expected a key length of 1..1024 bytes, got " + std::to_string(keyBytes));
    }
    HmacSha256 prf(password);
    QByteArray derived;
    derived.reserve(keyBytes);
    std::array<char, kDigestBytes> u{};
    std::array<char, kDigestBytes> t{};
    for (quint32 block = 1; derived.size() < keyBytes; ++block) {
        // U1 = PRF(P, S || INT(i)), big-endian block index.
        QByteArray first = salt;
        first.append(static_cast<char>((block >> 24) & 0xff));
        first.append(static_cast<char>((block >> 16) & 0xff));
        first.append(static_cast<char>((block >> 8) & 0xff));
        first.append(static_cast<char>(block & 0xff));
        prf.compute(first, u);
        t = u;
        for (int i = 1; i < iterations; ++i) {
            prf.compute(QByteArrayView(u.data(), kDigestBytes), u);
            for (qsizetype j = 0; j < kDigestBytes; ++j) t[static_cast<std::size_t>(j)] ^= u[static_cast<std::size_t>(j)];
        }
        derived.append(t.data(), std::min<qsizetype>(kDigestBytes, keyBytes - derived.size()));
    }
    return derived;
}

QString hashPassword(const QString& password, int iterations) {
    QByteArray salt(16, '\0');
    QRandomGenerator::system()->generate(salt.begin(), salt.end());
    const QByteArray key = pbkdf2HmacSha256(password.toUtf8(), salt, iterations, static_cast<int>(kDigestBytes));
    return QStringLiteral("%1$%2$%3$%4")
        .arg(kScheme)
        .arg(iterations)
        .arg(QString::fromLatin1(salt.toBase64()), QString::fromLatin1(key.toBase64()));
}

bool verifyPassword(const QString& password, const QString& encoded) {
    const Parsed p = parse(encoded);
    const QByteArray key = pbkdf2HmacSha256(password.toUtf8(), p.salt, p.iterations, static_cast<int>(p.key.size()));
    // Constant time: no early exit on the first differing byte.
    unsigned diff = 0;
    for (qsizetype i = 0; i < key.size(); ++i) {
        diff |= static_cast<unsigned>(static_cast<unsigned char>(key[i]) ^ static_cast<unsigned char>(p.key[i]));
    }
    return diff == 0;
}

int hashIterations(const QString& encoded) { return parse(encoded).iterations; }

}  // namespace armrehab::db
