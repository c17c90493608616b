// SPDX-License-Identifier: MIT
// fuzz_remote_message.cpp — libFuzzer target for the remote stream's client
// message parser (odomice/remote/client_message.hpp): every input is tried
// as a text and as a binary WebSocket message, and the contract every
// caller relies on (tests/remote/remote_message_contract.hpp) must hold.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string_view>

#include "remote_message_contract.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  using odomice::remote::MessageType;
  for (MessageType type : {MessageType::text, MessageType::binary}) {
    const std::string broken = odomice::remote::testing::check_client_message_contract(bytes, type);
    if (!broken.empty()) {
      std::fprintf(stderr, "fuzz_remote_message: contract broken (%s): %s\n",
                   type == MessageType::text ? "text" : "binary", broken.c_str());
      std::abort();
    }
  }
  return 0;
}
