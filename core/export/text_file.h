// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Buffered text output for the export writers: one file, written in 64 KiB
// blocks, every failure reported with the file's name (a full disk during an
// export says which file and why; nothing is silently truncated).

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

namespace armrehab::core {

class BufferedTextFile {
public:
    /// Creates (or truncates) `file`. @throws std::runtime_error "<file>: cannot create the file".
    explicit BufferedTextFile(const std::filesystem::path& file) : m_path(file), m_out(file, std::ios::binary | std::ios::trunc) {
        if (!m_out) throw std::runtime_error(file.string() + ": cannot create the file");
    }
    /// The text not yet written; append to it, then call flushIfLarge().
    std::string& buffer() { return m_buf; }
    void flushIfLarge() {
        if (m_buf.size() > (1U << 16)) flush();
    }
    /// Writes the rest and closes. @throws std::runtime_error "<file>: write error (disk full?)".
    void close() {
        flush();
        m_out.close();
        if (!m_out) throw std::runtime_error(m_path.string() + ": write error (disk full?)");
    }

private:
    void flush() {
        m_out.write(m_buf.data(), static_cast<std::streamsize>(m_buf.size()));
        if (!m_out) throw std::runtime_error(m_path.string() + ": write error (disk full?)");
        m_buf.clear();
    }
    std::filesystem::path m_path;
    std::ofstream m_out;
    std::string m_buf;
};

}  // namespace armrehab::core
