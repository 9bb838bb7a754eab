//! Biovision Hierarchy (BVH) motion capture files: a joint hierarchy with per-joint channels, then frames.
//!
//! Names are kept whole (`mixamorig:Hips`, names with spaces), any channel order and count is accepted per
//! joint (position channels on non-root joints too), and rotations compose in the listed order: the channels
//! `Zrotation Xrotation Yrotation` mean `R = R_z · R_x · R_y`, angles in degrees.

use glam::{DQuat, DVec3};

use crate::error::format_error;
use crate::{Error, Result};

/// Deepest joint nesting accepted (real skeletons have < 30 levels).
const MAX_DEPTH: usize = 256;
/// Most joints accepted.
const MAX_JOINTS: usize = 10_000;

/// One channel of a joint.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Channel {
    /// Translation along x.
    Xposition,
    /// Translation along y.
    Yposition,
    /// Translation along z.
    Zposition,
    /// Rotation about x, degrees.
    Xrotation,
    /// Rotation about y, degrees.
    Yrotation,
    /// Rotation about z, degrees.
    Zrotation,
}

impl Channel {
    fn parse(s: &str) -> Option<Self> {
        Some(match s.to_ascii_lowercase().as_str() {
            "xposition" => Self::Xposition,
            "yposition" => Self::Yposition,
            "zposition" => Self::Zposition,
            "xrotation" => Self::Xrotation,
            "yrotation" => Self::Yrotation,
            "zrotation" => Self::Zrotation,
            _ => return None,
        })
    }

    fn name(self) -> &'static str {
        match self {
            Self::Xposition => "Xposition",
            Self::Yposition => "Yposition",
            Self::Zposition => "Zposition",
            Self::Xrotation => "Xrotation",
            Self::Yrotation => "Yrotation",
            Self::Zrotation => "Zrotation",
        }
    }
}

/// A joint of the hierarchy.
#[derive(Clone, Debug, PartialEq)]
pub struct Joint {
    /// The name as written (may contain `:` and spaces).
    pub name: String,
    /// Index of the parent joint; `None` for a root.
    pub parent: Option<usize>,
    /// Rest offset from the parent, in the file's units.
    pub offset: DVec3,
    /// The joint's channels in file order.
    pub channels: Vec<Channel>,
    /// Offset of the `End Site` below this joint, if it has one.
    pub end_site: Option<DVec3>,
    /// Index of this joint's first channel within a frame.
    pub first_channel: usize,
}

/// A parsed BVH file.
#[derive(Clone, Debug, PartialEq)]
pub struct Bvh {
    /// Joints in file order (parents before children).
    pub joints: Vec<Joint>,
    /// Seconds per frame.
    pub frame_time: f64,
    /// All channel values, frame after frame (`num_frames × num_channels`).
    pub values: Vec<f64>,
}

impl Bvh {
    /// Parses BVH text (tabs, CRLF and any whitespace accepted).
    ///
    /// # Errors
    /// [`Error::Format`] (with the line) on malformed text: an unknown keyword or channel, a bad or non-finite
    /// number, no joints, a non-positive frame time, missing or extra frame values, joints nested deeper than 256
    /// levels or more than 10 000 joints.
    ///
    /// ```
    /// let text = "HIERARCHY\nROOT Hips\n{\n OFFSET 0 0 0\n CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n \
    ///             JOINT mixamorig:Spine\n {\n  OFFSET 0 10 0\n  CHANNELS 3 Zrotation Xrotation Yrotation\n  \
    ///             End Site\n  {\n   OFFSET 0 5 0\n  }\n }\n}\nMOTION\nFrames: 1\nFrame Time: 0.0333333\n\
    ///             0 90 0 0 0 0 0 0 90\n";
    /// let bvh = manikin_io::bvh::Bvh::parse(text)?;
    /// assert_eq!(bvh.joints[1].name, "mixamorig:Spine");
    /// assert_eq!(bvh.num_frames(), 1);
    /// # Ok::<(), manikin_io::Error>(())
    /// ```
    pub fn parse(text: &str) -> Result<Self> {
        Parser::new(text).parse()
    }

    /// Reads a `.bvh` file.
    ///
    /// # Errors
    /// [`Error::Io`] when the file cannot be read (or is not UTF-8); otherwise as [`Bvh::parse`].
    pub fn read(path: impl AsRef<std::path::Path>) -> Result<Self> {
        use crate::error::IoContext;
        let path = path.as_ref();
        let text = std::fs::read_to_string(path).at(path)?;
        Self::parse(&text)
    }

    /// Total channels per frame.
    pub fn num_channels(&self) -> usize {
        self.joints.iter().map(|j| j.channels.len()).sum()
    }

    /// Number of frames.
    pub fn num_frames(&self) -> usize {
        self.values
            .len()
            .checked_div(self.num_channels())
            .unwrap_or(0)
    }

    /// The channel values of frame `f`.
    pub fn frame(&self, f: usize) -> &[f64] {
        let c = self.num_channels();
        &self.values[f * c..(f + 1) * c]
    }

    /// Index of the joint called `name`.
    pub fn joint(&self, name: &str) -> Option<usize> {
        self.joints.iter().position(|j| j.name == name)
    }

    /// The local transform of `joint` at frame `f`: translation (rest offset plus any position channels) and
    /// rotation composed in channel order.
    pub fn local_transform(&self, joint: usize, f: usize) -> (DVec3, DQuat) {
        let j = &self.joints[joint];
        let vals = &self.frame(f)[j.first_channel..j.first_channel + j.channels.len()];
        let mut t = j.offset;
        let mut r = DQuat::IDENTITY;
        let mut has_position = false;
        for (&c, &v) in j.channels.iter().zip(vals) {
            match c {
                Channel::Xposition | Channel::Yposition | Channel::Zposition => {
                    if !has_position {
                        // Position channels replace the rest offset (the common convention for roots).
                        t = DVec3::ZERO;
                        has_position = true;
                    }
                    let axis = match c {
                        Channel::Xposition => DVec3::X,
                        Channel::Yposition => DVec3::Y,
                        _ => DVec3::Z,
                    };
                    t += axis * v;
                }
                Channel::Xrotation => r *= DQuat::from_rotation_x(v.to_radians()),
                Channel::Yrotation => r *= DQuat::from_rotation_y(v.to_radians()),
                Channel::Zrotation => r *= DQuat::from_rotation_z(v.to_radians()),
            }
        }
        (t, r)
    }

    /// World positions of every joint at frame `f` (forward kinematics).
    pub fn world_positions(&self, f: usize) -> Vec<DVec3> {
        let mut world: Vec<(DVec3, DQuat)> = Vec::with_capacity(self.joints.len());
        for (i, j) in self.joints.iter().enumerate() {
            let (t, r) = self.local_transform(i, f);
            world.push(match j.parent {
                Some(p) => (world[p].0 + world[p].1 * t, world[p].1 * r),
                None => (t, r),
            });
        }
        world.into_iter().map(|w| w.0).collect()
    }

    /// The file as BVH text; parsing it gives this `Bvh` back exactly (values are written with full precision).
    pub fn to_text(&self) -> String {
        let mut s = String::from("HIERARCHY\n");
        self.write_joint(&mut s, None, 0);
        s.push_str(&format!(
            "MOTION\nFrames: {}\nFrame Time: {}\n",
            self.num_frames(),
            self.frame_time
        ));
        for f in 0..self.num_frames() {
            let line: Vec<String> = self.frame(f).iter().map(|v| format!("{v}")).collect();
            s.push_str(&line.join(" "));
            s.push('\n');
        }
        s
    }

    /// Writes the file atomically.
    ///
    /// # Errors
    /// [`Error::Io`] when the file cannot be written.
    pub fn write(&self, path: impl AsRef<std::path::Path>) -> Result<()> {
        crate::write_atomic(path, self.to_text().as_bytes())
    }

    fn write_joint(&self, s: &mut String, parent: Option<usize>, depth: usize) {
        for (i, j) in self
            .joints
            .iter()
            .enumerate()
            .filter(|(_, j)| j.parent == parent)
        {
            let pad = "  ".repeat(depth);
            let kind = if parent.is_none() { "ROOT" } else { "JOINT" };
            s.push_str(&format!("{pad}{kind} {}\n{pad}{{\n", j.name));
            s.push_str(&format!(
                "{pad}  OFFSET {} {} {}\n",
                j.offset.x, j.offset.y, j.offset.z
            ));
            let names: Vec<&str> = j.channels.iter().map(|c| c.name()).collect();
            s.push_str(
                &format!("{pad}  CHANNELS {} {}\n", j.channels.len(), names.join(" "))
                    .replace(" \n", "\n"),
            );
            self.write_joint(s, Some(i), depth + 1);
            if let Some(e) = j.end_site {
                s.push_str(&format!(
                    "{pad}  End Site\n{pad}  {{\n{pad}    OFFSET {} {} {}\n{pad}  }}\n",
                    e.x, e.y, e.z
                ));
            }
            s.push_str(&format!("{pad}}}\n"));
        }
    }
}

/// A line-aware tokenizer: joint names run to the end of their line, everything else splits on whitespace.
struct Parser<'a> {
    lines: Vec<(usize, &'a str)>,
    line: usize,
    tokens: std::collections::VecDeque<&'a str>,
}

impl<'a> Parser<'a> {
    fn new(text: &'a str) -> Self {
        let lines = text
            .lines()
            .enumerate()
            .map(|(i, l)| (i + 1, l.trim()))
            .filter(|(_, l)| !l.is_empty())
            .collect();
        Self {
            lines,
            line: 0,
            tokens: Default::default(),
        }
    }

    fn err(&self, msg: impl std::fmt::Display) -> Error {
        let at = self
            .lines
            .get(self.line.saturating_sub(1))
            .map(|l| l.0)
            .unwrap_or(0);
        format_error("BVH", format!("line {at}: {msg}"))
    }

    /// The rest of the current line, or the next line, as one string.
    fn rest_of_line(&mut self) -> Result<String> {
        // The name is the rest of the line up to a brace ("ROOT Hips {"), which stays for the parser.
        let len = self
            .tokens
            .iter()
            .position(|t| *t == "{" || *t == "}")
            .unwrap_or(self.tokens.len());
        if len > 0 {
            let rest: Vec<&str> = self.tokens.drain(..len).collect();
            return Ok(rest.join(" "));
        }
        Err(self.err("expected a joint name"))
    }

    fn next(&mut self) -> Result<&'a str> {
        while self.tokens.is_empty() {
            let Some(&(_, l)) = self.lines.get(self.line) else {
                return Err(self.err("unexpected end of file"));
            };
            self.line += 1;
            self.tokens.extend(l.split_whitespace());
        }
        Ok(self.tokens.pop_front().expect("non-empty"))
    }

    fn expect(&mut self, want: &str) -> Result<()> {
        let t = self.next()?;
        if t.eq_ignore_ascii_case(want) {
            Ok(())
        } else {
            Err(self.err(format!("expected {want}, found {t:?}")))
        }
    }

    fn number(&mut self) -> Result<f64> {
        let t = self.next()?;
        let v: f64 = t
            .parse()
            .map_err(|_| self.err(format!("expected a number, found {t:?}")))?;
        if !v.is_finite() {
            return Err(self.err(format!("non-finite number {t:?}")));
        }
        Ok(v)
    }

    fn vec3(&mut self) -> Result<DVec3> {
        Ok(DVec3::new(self.number()?, self.number()?, self.number()?))
    }

    fn parse(mut self) -> Result<Bvh> {
        self.expect("HIERARCHY")?;
        let mut joints = Vec::new();
        let mut channels = 0;
        loop {
            let t = self.next()?;
            if t.eq_ignore_ascii_case("ROOT") {
                self.joint(None, 0, &mut joints, &mut channels)?;
            } else if t.eq_ignore_ascii_case("MOTION") {
                break;
            } else {
                return Err(self.err(format!("expected ROOT or MOTION, found {t:?}")));
            }
        }
        if joints.is_empty() {
            return Err(self.err("no joints"));
        }
        // "Frames: N" and "Frame Time: T", with any spacing around the colon.
        let frames = self.labelled("Frames")?;
        if frames.fract() != 0.0 || frames < 0.0 {
            return Err(self.err(format!("frame count {frames} is not a whole number")));
        }
        let frame_time = self.labelled("Frame Time")?;
        if frame_time <= 0.0 {
            return Err(self.err(format!("frame time {frame_time} must be positive")));
        }
        // Reserve no more than the text can hold (a value takes at least two characters), whatever the header
        // claims.
        let remaining: usize = self.lines[self.line..]
            .iter()
            .map(|l| l.1.len() + 1)
            .sum::<usize>()
            + self.tokens.iter().map(|t| t.len() + 1).sum::<usize>();
        let claimed = (frames as u128).saturating_mul(channels as u128);
        if claimed > (remaining as u128) / 2 + 1 {
            return Err(self.err(format!(
                "the header claims {frames} frames of {channels} channels but the file holds at most {} values",
                remaining / 2 + 1
            )));
        }
        let mut values = Vec::with_capacity(claimed as usize);
        for _ in 0..claimed {
            values.push(self.number().map_err(|e| match e {
                Error::Format { message, .. } if message.contains("end of file") => self.err(
                    format!("missing values: expected {frames} frames of {channels} channels"),
                ),
                e => e,
            })?);
        }
        if let Ok(extra) = self.next() {
            return Err(self.err(format!("unexpected {extra:?} after the last frame")));
        }
        Ok(Bvh {
            joints,
            frame_time,
            values,
        })
    }

    /// Reads `Label: value` where the label may span tokens and the colon may stand alone, end the label
    /// (`Frames:`) or start the value (`:2`), or join both (`Frames:2`).
    fn labelled(&mut self, label: &str) -> Result<f64> {
        let words: Vec<&str> = label.split(' ').collect();
        let mut rest = String::new();
        for (i, w) in words.iter().enumerate() {
            let t = self.next()?;
            let last = i + 1 == words.len();
            let head = t.as_bytes().get(..w.len());
            if !head.is_some_and(|h| h.eq_ignore_ascii_case(w.as_bytes()))
                || !last && t.len() != w.len()
            {
                return Err(self.err(format!("expected {label}:, found {t:?}")));
            }
            if last {
                // Whatever follows the label in this token: "", ":" or ":value".
                rest = t[w.len()..].to_string();
            }
        }
        if rest.is_empty() {
            rest = self.next()?.to_string();
        }
        let value = rest
            .strip_prefix(':')
            .ok_or_else(|| self.err(format!("expected ':' after {label}, found {rest:?}")))?;
        if value.is_empty() {
            return self.number();
        }
        let v: f64 = value
            .parse()
            .map_err(|_| self.err(format!("bad {label} value {value:?}")))?;
        if !v.is_finite() {
            return Err(self.err(format!("non-finite {label} {value:?}")));
        }
        Ok(v)
    }

    fn joint(
        &mut self,
        parent: Option<usize>,
        depth: usize,
        joints: &mut Vec<Joint>,
        channels: &mut usize,
    ) -> Result<()> {
        if depth > MAX_DEPTH {
            return Err(self.err(format!("joints nested deeper than {MAX_DEPTH}")));
        }
        if joints.len() >= MAX_JOINTS {
            return Err(self.err(format!("more than {MAX_JOINTS} joints")));
        }
        let name = self.rest_of_line()?;
        self.expect("{")?;
        self.expect("OFFSET")?;
        let offset = self.vec3()?;
        let index = joints.len();
        joints.push(Joint {
            name,
            parent,
            offset,
            channels: Vec::new(),
            end_site: None,
            first_channel: *channels,
        });
        let mut after_channels_allowed = true;
        loop {
            let t = self.next()?;
            if t.eq_ignore_ascii_case("CHANNELS") {
                // Frames list channels in declaration order, so a joint's channels must come before its children's.
                if !after_channels_allowed {
                    return Err(self.err(format!(
                        "CHANNELS of {:?} given twice or after its children",
                        joints[index].name
                    )));
                }
                after_channels_allowed = false;
                joints[index].first_channel = *channels;
                let n = self.number()?;
                if n.fract() != 0.0 || !(0.0..=6.0).contains(&n) {
                    return Err(self.err(format!("a joint has 0 to 6 channels, not {n}")));
                }
                for _ in 0..n as usize {
                    let c = self.next()?;
                    let ch = Channel::parse(c)
                        .ok_or_else(|| self.err(format!("unknown channel {c:?}")))?;
                    joints[index].channels.push(ch);
                }
                *channels += n as usize;
            } else if t.eq_ignore_ascii_case("JOINT") {
                after_channels_allowed = false;
                self.joint(Some(index), depth + 1, joints, channels)?;
            } else if t.eq_ignore_ascii_case("End") {
                after_channels_allowed = false;
                self.expect("Site")?;
                self.expect("{")?;
                self.expect("OFFSET")?;
                joints[index].end_site = Some(self.vec3()?);
                self.expect("}")?;
            } else if t == "}" {
                return Ok(());
            } else {
                return Err(self.err(format!(
                    "unexpected {t:?} in joint {:?}",
                    joints[index].name
                )));
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const WALK: &str = "HIERARCHY\r\nROOT Hips\r\n{\r\n\tOFFSET 0.0 0.0 0.0\r\n\tCHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\r\n\tJOINT Left Up Leg\r\n\t{\r\n\t\tOFFSET 10 0 0\r\n\t\tCHANNELS 3 Xrotation Yrotation Zrotation\r\n\t\tEnd Site\r\n\t\t{\r\n\t\t\tOFFSET 0 -40 0\r\n\t\t}\r\n\t}\r\n\tJOINT mixamorig:Spine\r\n\t{\r\n\t\tOFFSET 0 10 0\r\n\t\tCHANNELS 6 Xposition Yposition Zposition Yrotation Xrotation Zrotation\r\n\t}\r\n}\r\nMOTION\r\nFrames:\t2\r\nFrame Time: 0.04\r\n1 90 2 0 0 0 10 0 0 0 10 0 0 0 0\r\n1 91 2 90 0 0 0 90 0 0 10 0 0 0 45\r\n";

    #[test]
    fn parses_names_channels_and_frames() {
        let b = Bvh::parse(WALK).unwrap();
        assert_eq!(b.joints.len(), 3);
        assert_eq!(b.joints[1].name, "Left Up Leg");
        assert_eq!(b.joints[2].name, "mixamorig:Spine");
        assert_eq!(b.joints[1].end_site, Some(DVec3::new(0.0, -40.0, 0.0)));
        assert_eq!(b.num_channels(), 15);
        assert_eq!(b.num_frames(), 2);
        assert_eq!(b.frame_time, 0.04);
        // Frame 1: root turned 90° about z; the leg's offset (10, 0, 0) goes to (0, 10, 0) in the world.
        let w = b.world_positions(1);
        assert!((w[0] - DVec3::new(1.0, 91.0, 2.0)).length() < 1e-12);
        assert!((w[1] - DVec3::new(1.0, 101.0, 2.0)).length() < 1e-9);
        // The spine has its own position channels: they replace its offset.
        assert!(
            (w[2]
                - (w[0] + DQuat::from_rotation_z(90f64.to_radians()) * DVec3::new(0.0, 10.0, 0.0)))
            .length()
                < 1e-9
        );
    }

    #[test]
    fn euler_angles_compose_in_listed_order() {
        let b = Bvh::parse(WALK).unwrap();
        let (_, r) = b.local_transform(1, 1);
        let expect = DQuat::from_rotation_x(0.0)
            * DQuat::from_rotation_y(90f64.to_radians())
            * DQuat::from_rotation_z(0.0);
        assert!(r.abs_diff_eq(expect, 1e-12));
        let (_, r) = b.local_transform(2, 1);
        assert!(r.abs_diff_eq(DQuat::from_rotation_z(45f64.to_radians()), 1e-12));
    }

    #[test]
    fn round_trip_is_exact() {
        let b = Bvh::parse(WALK).unwrap();
        let again = Bvh::parse(&b.to_text()).unwrap();
        assert_eq!(again, b);
    }

    #[test]
    fn hostile_input_gets_typed_errors() {
        let cut = WALK.replace("Frames:\t2", "Frames: 1000000000");
        assert!(matches!(Bvh::parse(&cut), Err(Error::Format { .. })));
        let missing = WALK.rsplit_once("1 91").unwrap().0.to_string();
        let e = Bvh::parse(&missing).unwrap_err().to_string();
        assert!(
            e.contains("missing values") || e.contains("holds at most"),
            "{e}"
        );
        let deep = format!(
            "HIERARCHY\nROOT a\n{{\nOFFSET 0 0 0\n{}",
            "JOINT j\n{\nOFFSET 0 0 0\n".repeat(300)
        );
        assert!(Bvh::parse(&deep)
            .unwrap_err()
            .to_string()
            .contains("deeper"));
        assert!(Bvh::parse(
            "HIERARCHY\nROOT a\n{\nOFFSET 0 0 nan\n}\nMOTION\nFrames: 0\nFrame Time: 1\n"
        )
        .is_err());
        assert!(Bvh::parse("").is_err());
        assert!(Bvh::parse("HIERARCHY\nROOT a\n{\nOFFSET 0 0 0\nCHANNELS 9 Xrotation\n}").is_err());
        // Found by fuzzing: an astronomically large frame count.
        assert!(Bvh::parse(&WALK.replace("Frames:\t2", "Frames: 1e300")).is_err());
        // Found by fuzzing: braces after a name on its line are not part of the name.
        assert!(
            Bvh::parse(&WALK.replace("JOINT Left Up Leg\r\n\t{", "JOINT Left Up Leg\r{\t{"))
                .is_err()
        );
        assert_eq!(
            Bvh::parse(&WALK.replace("ROOT Hips\r\n{", "ROOT Hips {"))
                .unwrap()
                .joints[0]
                .name,
            "Hips"
        );
        // Found by fuzzing: a multi-byte character where the label's colon should be.
        assert!(Bvh::parse(&WALK.replace("Frame Time: 0.04", "Frame wO\u{575}")).is_err());
        // Labels with the colon attached to the value, or to both.
        assert_eq!(
            Bvh::parse(&WALK.replace("Frames:\t2", "Frames :2"))
                .unwrap()
                .num_frames(),
            2
        );
        assert_eq!(
            Bvh::parse(&WALK.replace("Frames:\t2", "Frames:2"))
                .unwrap()
                .num_frames(),
            2
        );
        // Found by fuzzing: a second CHANNELS line would make the written file unreadable.
        let twice = WALK.replace(
            "\t\t}\r\n\t}\r\n\tJOINT mixamorig",
            "\t\t}\r\n\t\tCHANNELS 1 Xrotation\r\n\t}\r\n\tJOINT mixamorig",
        );
        assert!(Bvh::parse(&twice)
            .unwrap_err()
            .to_string()
            .contains("twice or after"));
    }
}
