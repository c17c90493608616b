// SPDX-License-Identifier: MIT
// Anchor translation unit of the shared test precompiled headers (tests/CMakeLists.txt).
