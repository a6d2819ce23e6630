#!/usr/bin/python3
"""PyTorch reference of the lstm-sinusoid denoiser (paper section 5.1), for the inference-speed
comparison of bench_torch_inference: the same layers and sizes as src/mdn/nn/denoiser_nets.cpp
and vae.cpp, random weights, one thread, no gradients. Prints one JSON line with frames/second."""
import argparse, json, math, os, time

# One thread means one BLAS thread too: torch.set_num_threads(1) does not reach the OpenBLAS
# pthread pool, which otherwise runs the LSTM's matrix products on every core. It must be set
# before torch loads OpenBLAS.
os.environ["OPENBLAS_NUM_THREADS"] = "1"

import torch
import torch.nn as nn
import torch.nn.functional as F


class Block(nn.Module):
    def __init__(self, w):
        super().__init__()
        self.fc = nn.Linear(w, w)

    def forward(self, x):
        return x + F.leaky_relu(self.fc(x), 0.01)


class Decoder(nn.Module):
    def __init__(self, latent, hidden, blocks, out):
        super().__init__()
        h2 = hidden // 2
        layers = [nn.Linear(latent, h2), nn.LeakyReLU(0.01), nn.Linear(h2, hidden), nn.LeakyReLU(0.01),
                  nn.Linear(hidden, hidden), nn.LeakyReLU(0.01)] + [Block(hidden) for _ in range(blocks)]
        self.dec = nn.Sequential(*layers)
        self.out = nn.Linear(hidden, out)
        self.linear = nn.Linear(latent, out, bias=False)

    def forward(self, z):
        return self.out(self.dec(z)) + self.linear(z)


class LstmSinusoid(nn.Module):
    def __init__(self, a):
        super().__init__()
        self.a = a
        self.lstm = nn.LSTM(a.dim, a.hidden, a.layers, batch_first=True, bidirectional=True)
        self.fc1 = nn.Linear(a.window * 2 * a.hidden, a.fc)
        self.fc2 = nn.Linear(a.fc, a.fc)
        self.head = nn.Linear(a.fc, a.latent * (2 * a.harmonics + 1))
        self.decoder = Decoder(a.latent, a.vae_hidden, a.vae_blocks, a.dim)
        n = torch.arange(a.window, dtype=torch.float64).unsqueeze(1)
        i = torch.arange(1, a.harmonics + 1, dtype=torch.float64).unsqueeze(0)
        w = 2 * math.pi * i * a.f0 / a.fs * n
        self.register_buffer("basis", torch.cat([torch.sin(w), torch.cos(w)], 1).float())

    def forward(self, x):
        B = x.shape[0]
        h = F.elu(self.lstm(x)[0]).reshape(B, -1)
        h = F.elu(self.fc2(F.elu(self.fc1(h))))
        p = self.head(h).reshape(B, self.a.latent, 2 * self.a.harmonics + 1)
        nh = self.a.harmonics
        amp, phi, b = p[..., :nh], p[..., nh:2 * nh], p[..., 2 * nh]
        wts = torch.cat([amp * torch.cos(phi), amp * torch.sin(phi)], -1)
        z = torch.matmul(self.basis, wts.transpose(-1, -2)) + b.unsqueeze(-2)
        return self.decoder(z)


def main():
    ap = argparse.ArgumentParser()
    for k, v in dict(dim=48, window=60, hidden=128, layers=3, fc=256, harmonics=16, latent=28, vae_hidden=512, vae_blocks=3,
                     batch=64, reps=5).items():
        ap.add_argument("--" + k.replace("_", "-"), type=int, default=v)
    ap.add_argument("--f0", type=float, default=0.25)
    ap.add_argument("--fs", type=float, default=30.0)
    a = ap.parse_args()
    torch.set_num_threads(1)
    torch.manual_seed(0)
    net = LstmSinusoid(a).eval()
    x = 0.3 * torch.randn(a.batch, a.window, a.dim)
    with torch.no_grad():
        net(x)
        t0 = time.perf_counter()
        for _ in range(a.reps):
            net(x)
        dt = (time.perf_counter() - t0) / a.reps
    print(json.dumps({"frames_per_second": a.batch * a.window / dt, "seconds_per_batch": dt, "torch": torch.__version__}))


if __name__ == "__main__":
    main()
