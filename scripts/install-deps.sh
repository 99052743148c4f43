#!/usr/bin/env bash
# Installs the Debian 12 packages pcl_gamma needs (root or sudo).
set -euo pipefail
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
# libcgal-dev is optional: only bench/ uses it, as the peer we measure against.
$SUDO apt-get install -y -qq --no-install-recommends \
  cmake make g++ libpcl-dev libeigen3-dev libboost-dev libgtest-dev \
  python3 python3-catkin-pkg libcgal-dev >/dev/null
