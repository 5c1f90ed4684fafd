control: 300
