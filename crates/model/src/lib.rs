#[cfg(test)]
mod tests {
    #[test]
    fn smoke() {
        let a = tch::Tensor::from_slice(&[1.0f32, 2.0, 3.0]);
        let b = (&a * 2.0).sum(tch::Kind::Float);
        assert_eq!(f64::try_from(b).unwrap(), 12.0);
        println!("threads {}", tch::get_num_threads());
    }
}
