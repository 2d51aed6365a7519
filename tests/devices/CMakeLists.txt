# devices tests (Shimmer3 emulator, robot link, recording).
