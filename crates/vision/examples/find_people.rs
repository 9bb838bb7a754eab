//! Finds the people in a photo and draws what was found: landmarks, hands, face and mask.
//!
//! ```sh
//! cargo run --release -p manikin-vision --example find_people -- photo.jpg [out.png]
//! ```
//! Prints each person's box, score and what is outside the picture, and writes the overlay
//! (default `out/find_people.png`).

use std::time::Instant;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let path = args.next().ok_or("usage: find_people PHOTO [OUT.png]")?;
    let out = args.next().unwrap_or_else(|| "out/find_people.png".into());
    let photo = manikin_io::image::read_rgba8(&path)?;
    let start = Instant::now();
    let vision = manikin_vision::Vision::new()?;
    let loaded = start.elapsed();
    let people = match vision.people(&photo) {
        Ok(people) => people,
        Err(e @ manikin_vision::Error::NoPerson { .. }) => {
            println!("{path}: {e}");
            return Ok(());
        }
        Err(e) => return Err(e.into()),
    };
    println!(
        "{path} ({}×{}): {} people in {:.2} s (networks loaded in {:.2} s)",
        photo.width(),
        photo.height(),
        people.len(),
        (start.elapsed() - loaded).as_secs_f32(),
        loaded.as_secs_f32()
    );
    for (i, p) in people.iter().enumerate() {
        let missing = p.missing(photo.width(), photo.height());
        println!(
            "  person {i}: score {:.2}, presence {:.2}, body {:.0} px, mask {:.1} % of the photo, hands {}/{}, face {}, missing: {}",
            p.detection.score,
            p.presence,
            p.detection.body_size(),
            100.0 * p.mask.coverage(),
            p.left_hand.as_ref().map_or("-".to_string(), |h| format!("{:.2}", h.presence)),
            p.right_hand.as_ref().map_or("-".to_string(), |h| format!("{:.2}", h.presence)),
            p.face.as_ref().map_or("-".to_string(), |f| format!("{:.2}", f.presence)),
            if missing.is_empty() { "nothing".to_string() } else { missing.join(", ") },
        );
    }
    if let Some(dir) = std::path::Path::new(&out).parent() {
        std::fs::create_dir_all(dir)?;
    }
    manikin_io::image::write_png(&out, &manikin_vision::draw::overlay(&photo, &people))?;
    println!("wrote {out}");
    Ok(())
}
