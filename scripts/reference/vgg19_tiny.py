"""A tiny VGG19-shaped checkpoint for testing the perceptual-loss loader without the real weights.

torchvision's `vgg19().features` layout (16 convolutions in an nn.Sequential with ReLUs and max-pools between,
keys `features.{0,2,5,...,34}.{weight,bias}`), every width divided by 16, random weights from a fixed seed.
Writes `crates/texgan/tests/fixtures/vgg19_tiny.pth` and the reference features of a fixed 32×32 input after
relu1_2, relu2_2, relu3_4 and relu4_4 (inputs normalised with the ImageNet mean and std, as the loss does) to
`crates/texgan/tests/fixtures/vgg19_tiny_features.json`.

    python3 scripts/reference/vgg19_tiny.py
"""
import json, pathlib
import torch, torch.nn as nn

PLAN = [64, 64, "M", 128, 128, "M", 256, 256, 256, 256, "M", 512, 512, 512, 512, "M", 512, 512, 512, 512, "M"]
DIV = 16


def features():
    layers, cin = [], 3
    for v in PLAN:
        if v == "M":
            layers.append(nn.MaxPool2d(2, 2))
        else:
            layers += [nn.Conv2d(cin, v // DIV, 3, padding=1), nn.ReLU(inplace=False)]
            cin = v // DIV
    return nn.Sequential(*layers)


def main():
    torch.manual_seed(19)
    model = nn.Module()
    model.features = features()
    out = pathlib.Path(__file__).resolve().parents[2] / "crates/texgan/tests/fixtures"
    torch.save(model.state_dict(), out / "vgg19_tiny.pth")
    x = torch.linspace(0, 1, 3 * 32 * 32).reshape(1, 3, 32, 32)
    x = (x * 7.0).sin() * 0.5 + 0.5
    mean = torch.tensor([0.485, 0.456, 0.406]).view(1, 3, 1, 1)
    std = torch.tensor([0.229, 0.224, 0.225]).view(1, 3, 1, 1)
    h = (x - mean) / std
    taps = {3: "relu1_2", 8: "relu2_2", 17: "relu3_4", 26: "relu4_4"}
    feats = {}
    with torch.no_grad():
        for i, layer in enumerate(model.features):
            h = layer(h)
            if i in taps:
                feats[taps[i]] = {"shape": list(h.shape), "values": h.flatten().tolist()}
            if i == 26:
                break
    (out / "vgg19_tiny_features.json").write_text(json.dumps({"input": "sin(7·linspace(0,1,3072))/2+1/2, 1×3×32×32 in [0,1]", "features": feats}))
    print("wrote", out / "vgg19_tiny.pth", "and the features")


if __name__ == "__main__":
    main()
