"""Side-by-side training-step time: our burn GAN (criterion bench) vs a PyTorch pix2pix of the same shape.

Same networks as `manikin_texgan::gan` (U-Net depth 7 in the back view's frame, nearest-neighbour ×2 + 3×3
convolutions in the decoder, zero-initialised output; conditional PatchGAN 4 conv layers + logits), same losses
(BCE adversarial + 100·L1 + 10·feature matching), Adam β1 0.5; ngf 32, 128², batch 4, CPU, same thread count.

    python3 scripts/compare/pix2pix_vs_torch.py [--threads 2] [--steps 20] [--rounds 3] [--folded]

Ours computes each "nearest ×2 + 3×3 conv" as the equal 4×4 stride-2 transposed convolution (`gan::up_conv`);
`--folded` makes the PyTorch side do the same, for a like-for-like implementation as well as a like-for-like network.

Needs torch; runs `cargo bench --bench texgan -- "G\\+D step"` for our time, the two sides taking turns
`--rounds` times, and prints both (medians of the rounds) and the ratio.
"""
import argparse, re, subprocess, time
import torch, torch.nn as nn, torch.nn.functional as F


def ch(w, i):
    return w << min(i, 3)


class G(nn.Module):
    def __init__(self, depth=7, w=32):
        super().__init__()
        self.depth = depth
        self.downs = nn.ModuleList()
        self.dnorms = nn.ModuleList()
        for i in range(depth):
            cin = 4 if i == 0 else ch(w, i - 1)
            self.downs.append(nn.Conv2d(cin, ch(w, i), 4, 2, 1))
            self.dnorms.append(nn.BatchNorm2d(ch(w, i)) if 0 < i < depth - 1 else nn.Identity())
        self.ups = nn.ModuleList()
        self.unorms = nn.ModuleList()
        self.drops = nn.ModuleList()
        for k in range(depth - 1):
            level = depth - 2 - k
            cin = ch(w, depth - 1) if k == 0 else 2 * ch(w, level + 1)
            self.ups.append(nn.Conv2d(cin, ch(w, level), 3, 1, 1))
            self.unorms.append(nn.BatchNorm2d(ch(w, level)))
            self.drops.append(nn.Dropout(0.5) if (k < 3 and depth > 5) else nn.Identity())
        self.out = nn.Conv2d(2 * ch(w, 0), 3, 3, 1, 1)
        nn.init.zeros_(self.out.weight)
        nn.init.zeros_(self.out.bias)

    def forward(self, front, mask):
        m = torch.flip(front, [3])
        y = m * 0.98
        base = 0.5 * torch.log((1 + y) / (1 - y))
        x = torch.cat([m, torch.flip(mask, [3])], 1)
        skips = []
        for i, (c, n) in enumerate(zip(self.downs, self.dnorms)):
            if i > 0:
                x = F.leaky_relu(x, 0.2)
            x = n(c(x))
            skips.append(x)
        for k, (c, n, d) in enumerate(zip(self.ups, self.unorms, self.drops)):
            x = d(n(up_conv(c, F.relu(x))))
            x = torch.cat([x, skips[self.depth - 2 - k]], 1)
        return torch.tanh(base + up_conv(self.out, F.relu(x)))


FOLDED = False


def up_conv(c, x):
    """conv(nearest ×2 (x)); with --folded as the equal 4×4 stride-2 transposed convolution, as ours computes it."""
    if not FOLDED:
        return c(F.interpolate(x, scale_factor=2, mode="nearest"))
    w = c.weight
    for dim in (2, 3):
        t = [w.narrow(dim, i, 1) for i in range(3)]
        w = torch.cat([t[2], t[1] + t[2], t[0] + t[1], t[0]], dim)
    return F.conv_transpose2d(x, w.transpose(0, 1), c.bias, stride=2, padding=1)


class D(nn.Module):
    def __init__(self, w=32):
        super().__init__()
        spec = [(6, w, 2, False), (w, 2 * w, 2, True), (2 * w, 4 * w, 2, True), (4 * w, 8 * w, 1, True), (8 * w, 1, 1, False)]
        self.convs = nn.ModuleList([nn.Conv2d(i, o, 4, s, 1) for i, o, s, _ in spec])
        self.norms = nn.ModuleList([nn.BatchNorm2d(o) if n else nn.Identity() for _, o, _, n in spec])

    def forward(self, front, back):
        x = torch.cat([torch.flip(front, [3]), back], 1)
        feats = []
        for i, (c, n) in enumerate(zip(self.convs, self.norms)):
            x = c(x)
            if i == len(self.convs) - 1:
                break
            x = F.leaky_relu(n(x), 0.2)
            feats.append(x)
        return x, feats


def step(g, d, og, od, front, mask, back):
    bce = nn.BCEWithLogitsLoss()
    fake = g(front, mask)
    rl, rf = d(front, back)
    fl, _ = d(front, fake.detach())
    ld = 0.5 * (bce(rl, torch.ones_like(rl)) + bce(fl, torch.zeros_like(fl)))
    od.zero_grad(); ld.backward(); od.step()
    lg, ff = d(front, fake)
    fm = sum((a - b.detach()).abs().mean() for a, b in zip(ff, rf))
    loss = bce(lg, torch.ones_like(lg)) + 100 * (fake - back).abs().mean() + 10 * fm
    og.zero_grad(); loss.backward(); og.step()


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--steps", type=int, default=20)
    ap.add_argument("--rounds", type=int, default=3, help="turns of each side, alternating")
    ap.add_argument("--folded", action="store_true", help="PyTorch decoder as a folded transposed conv too")
    a = ap.parse_args()
    global FOLDED
    FOLDED = a.folded
    if a.folded:  # the two forms are one function
        c, x = nn.Conv2d(5, 6, 3, 1, 1), torch.randn(2, 5, 7, 9)
        plain = c(F.interpolate(x, scale_factor=2, mode="nearest"))
        assert torch.allclose(up_conv(c, x), plain, atol=1e-5)
    torch.set_num_threads(a.threads)
    torch.manual_seed(0)
    g, d = G(), D()
    og = torch.optim.Adam(g.parameters(), 2e-4, betas=(0.5, 0.999))
    od = torch.optim.Adam(d.parameters(), 2e-4, betas=(0.5, 0.999))
    front = torch.rand(4, 3, 128, 128) * 2 - 1
    back = torch.rand(4, 3, 128, 128) * 2 - 1
    mask = (torch.rand(4, 1, 128, 128) > 0.5).float()
    for _ in range(3):
        step(g, d, og, od, front, mask, back)
    import os
    env = {**os.environ, "RAYON_NUM_THREADS": str(a.threads)}
    form = "folded transposed-conv decoder" if a.folded else "nearest ×2 + conv decoder"
    torch_rounds, our_rounds = [], []
    # The two sides take turns so that bursts of other work on a shared machine fall on both.
    for r in range(a.rounds):
        times = []
        for _ in range(a.steps):
            t = time.perf_counter()
            step(g, d, og, od, front, mask, back)
            times.append(time.perf_counter() - t)
        times.sort()
        torch_rounds.append(times[len(times) // 2])
        out = subprocess.run(
            ["cargo", "bench", "--bench", "texgan", "--", "G\\+D step"], capture_output=True, text=True, env=env,
        ).stdout
        m = re.search(r"time:\s+\[\S+ \S+ (\S+) (\S+)", out)
        if not m:
            print(out)
            raise SystemExit("could not read the criterion result")
        value, unit = float(m.group(1)), m.group(2)
        our_rounds.append(value * {"s": 1.0, "ms": 1e-3, "µs": 1e-6}[unit])
        print(f"round {r + 1}: PyTorch {torch_rounds[-1] * 1e3:.0f} ms, manikin {our_rounds[-1] * 1e3:.0f} ms, "
              f"ratio {our_rounds[-1] / torch_rounds[-1]:.2f}")
    torch_s, ours = sorted(torch_rounds)[a.rounds // 2], sorted(our_rounds)[a.rounds // 2]
    print(f"PyTorch {torch.__version__} ({form}), {a.threads} threads: {torch_s * 1e3:.0f} ms per G+D step "
          f"(median of {a.rounds} rounds' medians of {a.steps} steps)")
    print(f"manikin (burn Flex), {a.threads} threads: {ours * 1e3:.0f} ms per G+D step (median of {a.rounds} rounds' "
          f"criterion medians)")
    print(f"ratio ours / PyTorch: {ours / torch_s:.2f}")


if __name__ == "__main__":
    main()
