// Boost.Asio and Beast, as the console's server and its tests include them. Boost 1.74's
// asio/awaitable.hpp uses std::exchange without including <utility>, which GCC 12's standard
// library no longer brings in on the way: it comes first here, kept there from include sorting.
#pragma once

// clang-format off
#include <utility>
#include <boost/asio.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>
// clang-format on
