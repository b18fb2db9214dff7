# Sourced by scripts/neuform and scripts/test: makes sure the project-local
# libtorch exists, then points the build at it.
#
# libtorch 2.11.0 (what tch 0.24 needs) comes from PyPI's torch==2.11.0 wheel,
# installed into .venv without its dependencies: the CPU library needs only
# the CUDA runtime and CUPTI (libcudart.so.13, libcupti.so.13), about 1.3 GB
# in all, not the 4.7 GB of the full CUDA stack. `import torch` in Python
# does not work in this environment (it wants cuDNN); nothing here needs it:
# the build reads the wheel's include/ and lib/ folders directly.
#
# NEUFORM_CUDA=1 installs the whole CUDA stack too, for GPU machines
# (then build with `--features cuda`).
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
venv="$root/.venv"
site="$venv/lib/python3.11/site-packages"
if [ ! -f "$site/torch/lib/libtorch_cpu.so" ] || { [ "${NEUFORM_CUDA:-0}" = 1 ] && [ ! -d "$site/nvidia/cudnn" ]; }; then
  echo "setting up libtorch 2.11.0 in $venv (first use only)" >&2
  python3 -m venv "$venv"
  if [ "${NEUFORM_CUDA:-0}" = 1 ]; then
    "$venv/bin/pip" install --quiet --disable-pip-version-check "torch==2.11.0"
  else
    "$venv/bin/pip" install --quiet --disable-pip-version-check --no-deps \
      "torch==2.11.0" "nvidia-cuda-runtime==13.0.96.*" "nvidia-cuda-cupti==13.0.85.*"
  fi
fi
export LIBTORCH="$site/torch"
export LIBTORCH_CXX11_ABI=1
