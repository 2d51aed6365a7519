// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// A fixed-capacity ring buffer: the live screens keep a bounded history
// whatever the session length (memory is allocated once, at construction).

#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

namespace armrehab::ui {

template <typename T>
class RingBuffer {
public:
    /// @throws std::invalid_argument for a zero capacity.
    explicit RingBuffer(std::size_t capacity) : m_items(capacity) {
        if (capacity == 0) throw std::invalid_argument("RingBuffer: expected a capacity > 0, got 0");
    }

    /// Appends `item`; when full, the oldest item is overwritten.
    void push(const T& item) {
        m_items[(m_first + m_size) % m_items.size()] = item;
        if (m_size < m_items.size()) {
            ++m_size;
        } else {
            m_first = (m_first + 1) % m_items.size();
        }
    }
    /// Drops the oldest item (no-op when empty).
    void popFront() {
        if (m_size == 0) return;
        m_first = (m_first + 1) % m_items.size();
        --m_size;
    }
    void clear() {
        m_first = 0;
        m_size = 0;
    }

    [[nodiscard]] std::size_t size() const { return m_size; }
    [[nodiscard]] std::size_t capacity() const { return m_items.size(); }
    [[nodiscard]] bool empty() const { return m_size == 0; }
    /// 0 = oldest. Unchecked (callers iterate below size()).
    [[nodiscard]] const T& operator[](std::size_t i) const { return m_items[(m_first + i) % m_items.size()]; }
    [[nodiscard]] const T& front() const { return (*this)[0]; }
    [[nodiscard]] const T& back() const { return (*this)[m_size - 1]; }

private:
    std::vector<T> m_items;
    std::size_t m_first = 0;
    std::size_t m_size = 0;
};

}  // namespace armrehab::ui
